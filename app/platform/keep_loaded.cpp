// RTLD_NODELETE for every library loaded so far, in sanitizer builds (see keep_loaded.h).
#include "platform/keep_loaded.h"

#ifdef ONLAB_SANITIZE

#include <dlfcn.h>
#include <link.h>

#include <string>
#include <vector>

namespace onlab::platform {

void keep_loaded_libraries()
{
    std::vector<std::string> names;
    dl_iterate_phdr(
        [](dl_phdr_info* info, size_t, void* out) {
            if (info->dlpi_name != nullptr && info->dlpi_name[0] != '\0')
                static_cast<std::vector<std::string>*>(out)->push_back(info->dlpi_name);
            return 0;
        },
        &names);
    // RTLD_NOLOAD loads nothing new; the reference taken is never dropped, on purpose.
    for (const std::string& name : names)
        dlopen(name.c_str(), RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);
}

} // namespace onlab::platform

#else

namespace onlab::platform {

void keep_loaded_libraries() {}

} // namespace onlab::platform

#endif
