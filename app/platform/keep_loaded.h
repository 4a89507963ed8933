// Sanitizer builds only: keeps the GL drivers loaded until exit, so leak reports can name them.
#pragma once

namespace onlab::platform {

// LeakSanitizer reports at exit, but Mesa's EGL and GLX unload their DRI driver (swrast_dri.so)
// at eglTerminate and on closing the display, before that: a leak allocated in the driver then
// has a stack of "<unknown module>" frames that no suppression can match (or, worse, one that
// names whatever library was mapped there since). In ONLAB_SANITIZE builds this marks every
// shared library loaded so far RTLD_NODELETE; in every other build it does nothing.
void keep_loaded_libraries();

} // namespace onlab::platform
