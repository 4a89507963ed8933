// Routes GLEW's entry-point lookups to the current platform's GetProcAddress.
#pragma once

namespace onlab::gl {

using GlProc = void (*)();
using ProcLoader = GlProc (*)(const char* name);

// Debian's GLEW is built for GLX: glewInit() looks every entry point up with
// glXGetProcAddressARB, which knows nothing of an OSMesa (or EGL) context, so under OSMesa it
// fails with "Missing GL version". Calls glewInit() with those lookups answered by `loader`
// (for gl* names; glX* names still go to GLX, which GLEW also asks for) and throws
// EnvironmentError with GLEW's message if it fails.
void init_glew(ProcLoader loader);

// What GLX itself returns for a name, bypassing the routing: for the test that shows the
// routing is needed.
GlProc glx_get_proc_address(const char* name);

} // namespace onlab::gl
