// base/fd.h.
#include "base/fd.h"

#include <unistd.h>

#include <cerrno>

namespace onlab {

UniqueFd::~UniqueFd()
{
    if (fd >= 0)
        ::close(fd);
}

void write_all(int fd, const char* data, size_t size)
{
    while (size > 0) {
        const ssize_t n = ::write(fd, data, size);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return;
        data += n;
        size -= static_cast<size_t>(n);
    }
}

} // namespace onlab
