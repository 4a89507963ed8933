// A unit UV sphere as indexed triangles, counter-clockwise seen from outside.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "gl/gl.h"

namespace onlab {

struct SphereMeshData {
    std::vector<glm::vec3> positions; // also the normals
    std::vector<uint32_t> indices;
};

SphereMeshData make_sphere(int segments); // segments around, segments/2 from pole to pole

// Segments around a sphere of this radius so that the polygon's silhouette stays within a quarter
// pixel of the circle (r (1 - cos(pi/n)) <= 0.25), and no finer.
int sphere_segments_for_radius(double radius_px);

class SphereMesh {
  public:
    explicit SphereMesh(int segments);
    void draw() const;
    int vertex_count() const { return vertices_; }

  private:
    gl::Object vao_, vbo_, ibo_;
    int vertices_ = 0;
    GLsizei index_count_ = 0;
};

} // namespace onlab
