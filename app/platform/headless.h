// The headless platform: an OSMesa OpenGL 3.3 core context with GLEW loaded. The renderer draws
// into its own framebuffer object; this only makes a context current.
#pragma once

#include <memory>
#include <string>

namespace onlab::platform {

class HeadlessContext {
  public:
    // Throws EnvironmentError if OSMesa cannot give a 3.3 core context.
    HeadlessContext();
    ~HeadlessContext();
    HeadlessContext(const HeadlessContext&) = delete;
    HeadlessContext& operator=(const HeadlessContext&) = delete;

    std::string description() const; // "OSMesa: llvmpipe (LLVM 15.0.6, 256 bits), 4.5 ..."

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace onlab::platform
