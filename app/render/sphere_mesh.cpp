// UV sphere tessellation and its GL buffers.
#include "render/sphere_mesh.h"

#include <algorithm>
#include <cmath>

#include "base/numbers.h"

namespace onlab {

SphereMeshData make_sphere(int segments)
{
    const int rings = segments / 2;
    SphereMeshData mesh;
    for (int j = 0; j <= rings; ++j) {
        const double theta = kPi * j / rings; // from +y down to -y
        for (int i = 0; i <= segments; ++i) {
            const double phi = 2.0 * kPi * i / segments;
            mesh.positions.emplace_back(std::sin(theta) * std::cos(phi), std::cos(theta),
                                        -std::sin(theta) * std::sin(phi));
        }
    }
    const auto at = [&](int j, int i) { return static_cast<uint32_t>(j * (segments + 1) + i); };
    for (int j = 0; j < rings; ++j) {
        for (int i = 0; i < segments; ++i) {
            if (j != 0)
                mesh.indices.insert(mesh.indices.end(), {at(j, i), at(j + 1, i), at(j, i + 1)});
            if (j != rings - 1)
                mesh.indices.insert(mesh.indices.end(),
                                    {at(j, i + 1), at(j + 1, i), at(j + 1, i + 1)});
        }
    }
    return mesh;
}

SphereMesh::SphereMesh(int segments)
    : vao_(gl::make_vertex_array()), vbo_(gl::make_buffer()), ibo_(gl::make_buffer())
{
    const SphereMeshData mesh = make_sphere(segments);
    vertices_ = static_cast<int>(mesh.positions.size());
    index_count_ = static_cast<GLsizei>(mesh.indices.size());
    glBindVertexArray(vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, vbo_.get());
    glBufferData(GL_ARRAY_BUFFER, mesh.positions.size() * sizeof(glm::vec3), mesh.positions.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo_.get());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(uint32_t),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
    glBindVertexArray(0);
    gl::check_error("creating the sphere mesh");
}

void SphereMesh::draw() const
{
    glBindVertexArray(vao_.get());
    glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
}

int sphere_segments_for_radius(double radius_px)
{
    const double max_sag_px = 0.25;
    if (radius_px <= max_sag_px)
        return 8;
    const int n = static_cast<int>(std::ceil(kPi / std::acos(1.0 - max_sag_px / radius_px)));
    return std::clamp(n + (n & 1), 8, 1024);
}

} // namespace onlab
