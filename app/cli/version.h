// `onlab --version`: the version, where the runtime files are found, and each headless backend.
#pragma once

namespace onlab {

// The version, the default shader, scene and error-table paths, and each headless backend with
// its renderer (or why it is unavailable), on stdout.
int run_version();

} // namespace onlab
