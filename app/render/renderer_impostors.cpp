// The impostor geometry's frame: every sphere one instance of a point (or of a 4-vertex quad where
// one is too wide for a point), the consecutive spheres of one program (and one LUT switch) drawn
// by one instanced call; or, for a grid of small spheres, tiles: one triangle over the viewport
// per rectangle of a run's cells, cut to it by the scissor, each pixel finding its cell's sphere.
#include "render/renderer.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "brdf/oren_nayar.h"

namespace onlab {

namespace {

// One sphere's per-instance attributes (impostor.vert's locations 0 to 3).
struct Instance {
    float center_radius_px[3];
    float material[4];    // sigma, rho
    float roughness_a[4]; // r09, r13, r33, r57
    float roughness_b[2]; // fon_r, fon_a
};

Instance instance_of(const SphereDraw& d)
{
    // The sigma-dependent constants, once per sphere here rather than per fragment.
    const brdf::Roughness<double> r = brdf::on_roughness(d.sigma);
    return {{float(d.center_px.x), float(d.center_px.y), float(d.radius_px)},
            {float(d.sigma), float(d.rho.x), float(d.rho.y), float(d.rho.z)},
            {float(r.r09), float(r.r13), float(r.r33), float(r.r57)},
            {float(r.fon_r), float(r.fon_a)}};
}

void point_attributes(size_t first)
{
    const auto at = [&](GLuint location, GLint size, size_t offset) {
        glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Instance),
                              reinterpret_cast<const void*>(first * sizeof(Instance) + offset));
    };
    at(0, 3, offsetof(Instance, center_radius_px));
    at(1, 4, offsetof(Instance, material));
    at(2, 4, offsetof(Instance, roughness_a));
    at(3, 2, offsetof(Instance, roughness_b));
}

// Whether any two spheres' squares overlap: each is impostor.vert's, r + 1/2 from its centre, and
// holds every pixel that its sphere's coverage reaches. Where none do, every pixel is written by
// one square at most, and a pixel outside its sphere's circle may write the background. A sweep
// over the squares sorted by their left edge, each compared with those that start before it ends;
// squares that only touch share no pixel that either sphere covers.
bool quads_overlap(const std::vector<SphereDraw>& draws)
{
    std::vector<const SphereDraw*> by_left;
    for (const SphereDraw& d : draws)
        by_left.push_back(&d);
    const auto reach = [](const SphereDraw* d) { return d->radius_px + 0.5; };
    const auto left = [&](const SphereDraw* d) { return d->center_px.x - reach(d); };
    std::sort(by_left.begin(), by_left.end(),
              [&](const SphereDraw* a, const SphereDraw* b) { return left(a) < left(b); });
    for (size_t i = 0; i < by_left.size(); ++i) {
        const SphereDraw* a = by_left[i];
        for (size_t j = i + 1; j < by_left.size() && left(by_left[j]) < a->center_px.x + reach(a);
             ++j) {
            const SphereDraw* b = by_left[j];
            if (std::abs(a->center_px.y - b->center_px.y) < reach(a) + reach(b))
                return true;
        }
    }
    return false;
}

// Whether every sphere can be drawn as a point: its square, 2 (r + 1/2) pixels wide, within the
// GL's largest point, and its centre inside the viewport (GL clips a point whole by its centre).
bool points_fit(const std::vector<SphereDraw>& draws, int width, int height, float largest_point)
{
    return std::all_of(draws.begin(), draws.end(), [&](const SphereDraw& d) {
        const glm::dvec2 c = d.center_px;
        return 2 * (d.radius_px + 0.5) <= largest_point && c.x > 0 && c.x < width && c.y > 0 &&
               c.y < height;
    });
}

// The first pixel whose centre lies at or beyond `edge`, an edge between cells: each pixel is in
// the cell that holds its centre.
int first_pixel_from(double edge) { return int(std::ceil(edge - 0.5)); }

// The scissor rectangles (x, y, width, height in pixels) that hold the cells of the spheres
// [first, first + count) of the grid's row-by-row order, and no other cell's pixel: a partial
// first row, the whole rows, a partial last row.
std::vector<std::array<int, 4>> run_rectangles(const GridCells& cells, size_t first, size_t count)
{
    const auto rectangle = [&](int row_top, int row_bottom, int column, int column_end) {
        const double x = cells.origin_px.x, y = cells.origin_px.y, side = cells.cell_px;
        const int x0 = first_pixel_from(x + column * side);
        const int x1 = first_pixel_from(x + column_end * side);
        const int y0 = first_pixel_from(y + (cells.rows - 1 - row_bottom) * side);
        const int y1 = first_pixel_from(y + (cells.rows - row_top) * side);
        return std::array<int, 4>{x0, y0, x1 - x0, y1 - y0};
    };
    const int columns = cells.columns;
    std::vector<std::array<int, 4>> out;
    int at = int(first);
    const int end = int(first + count);
    if (at % columns != 0) { // a partial first row
        const int row_end = std::min(end, (at / columns + 1) * columns);
        out.push_back(
            rectangle(at / columns, at / columns, at % columns, (row_end - 1) % columns + 1));
        at = row_end;
    }
    if (end - at >= columns) { // the whole rows
        const int rows = (end - at) / columns;
        out.push_back(rectangle(at / columns, at / columns + rows - 1, 0, columns));
        at += rows * columns;
    }
    if (at < end) // a partial last row
        out.push_back(rectangle(at / columns, at / columns, 0, end - at));
    return out;
}

} // namespace

size_t Renderer::bind_tiles(const FramePlan& plan)
{
    // The grid's spheres have their column's sigma and the grid's rho (scene_draws).
    const std::vector<float> sigmas(plan.sigmas.begin(), plan.sigmas.end());
    if (!tile_vao_) {
        tile_vao_ = gl::make_vertex_array();
        tile_sigmas_ = gl::make_buffer();
        tile_texture_ = gl::make_texture();
    }
    glBindVertexArray(tile_vao_.get()); // no vertex attributes
    glBindBuffer(GL_TEXTURE_BUFFER, tile_sigmas_.get());
    const size_t bytes = sigmas.size() * sizeof(float);
    glBufferData(GL_TEXTURE_BUFFER, GLsizeiptr(bytes), sigmas.data(), GL_STREAM_DRAW);
    glBindBuffer(GL_TEXTURE_BUFFER, 0);
    glActiveTexture(GLenum(GL_TEXTURE0 + kColumnSigmasUnit));
    glBindTexture(GL_TEXTURE_BUFFER, tile_texture_.get());
    glTexBuffer(GL_TEXTURE_BUFFER, GL_R32F, tile_sigmas_.get());
    glActiveTexture(GL_TEXTURE0);
    return bytes;
}

size_t Renderer::bind_instances(const std::vector<SphereDraw>& draws)
{
    std::vector<Instance> instances;
    instances.reserve(draws.size());
    for (const SphereDraw& d : draws)
        instances.push_back(instance_of(d));
    if (!impostor_vao_) {
        GLfloat range[2] = {1, 1};
        glGetFloatv(GL_POINT_SIZE_RANGE, range); // the context's: asked once
        largest_point_px_ = range[1];
        impostor_vao_ = gl::make_vertex_array();
        instance_buffer_ = gl::make_buffer();
        glBindVertexArray(impostor_vao_.get());
        for (GLuint location = 0; location < 4; ++location) {
            glEnableVertexAttribArray(location);
            glVertexAttribDivisor(location, 1);
        }
    }
    glBindVertexArray(impostor_vao_.get());
    glBindBuffer(GL_ARRAY_BUFFER, instance_buffer_.get());
    const size_t bytes = instances.size() * sizeof(Instance);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(bytes), instances.data(), GL_STREAM_DRAW);
    return bytes;
}

void Renderer::draw_tiles(const SphereProgram& p, const FramePlan& plan, const GridCells& cells,
                          size_t first, size_t count)
{
    glUniform4f(p.grid, float(cells.origin_px.x), float(cells.origin_px.y), float(cells.cell_px),
                float(cells.radius_px()));
    glUniform4f(p.grid_rho_columns, float(plan.rho.x), float(plan.rho.y), float(plan.rho.z),
                float(cells.columns));
    glEnable(GL_SCISSOR_TEST); // on only here: nothing between throws
    for (const std::array<int, 4>& r : run_rectangles(cells, first, count)) {
        glScissor(r[0], r[1], r[2], r[3]);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    glDisable(GL_SCISSOR_TEST);
}

void Renderer::draw_impostors(const FramePlan& plan, bool tiles, FrameUse& use)
{
    const std::vector<SphereDraw>& draws = plan.spheres;
    // The tiles' table of sigmas, or the instances.
    if (tiles)
        use.tile_table_bytes = bind_tiles(plan);
    else
        use.instance_bytes = bind_instances(draws);
    // The grid alone, its squares within their cells, needs no sweep.
    const bool over_background = plan.separate_cells || !quads_overlap(draws);
    if (over_background)
        glDisable(GL_BLEND);
    use.tiles = tiles;
    use.points = !tiles && points_fit(draws, width_, height_, largest_point_px_);
    if (use.points)
        glEnable(GL_PROGRAM_POINT_SIZE);
    GLuint current = 0;
    for (const ShadingRun& run : plan.runs) {
        const ProgramKey key = program_key(run, plan, tiles);
        const SphereProgram& p = program_for(key);
        if (std::find(use.keys.begin(), use.keys.end(), key) == use.keys.end())
            use.keys.push_back(key);
        if (p.program.get() != current) { // per-frame uniforms, once per program switch
            current = p.program.get();
            glUseProgram(current);
            set_frame_uniforms(p, key, plan);
            glUniform1i(p.over_background, over_background ? 1 : 0);
            glUniform1i(p.points, use.points ? 1 : 0);
        }
        set_material_switches(p, run.model);
        if (tiles) {
            draw_tiles(p, plan, *plan.separate_cells, run.first, run.count);
        } else {
            point_attributes(run.first);
            glDrawArraysInstanced(use.points ? GL_POINTS : GL_TRIANGLE_STRIP, 0, use.points ? 1 : 4,
                                  GLsizei(run.count));
        }
        use.draws.push_back({key, run.model.lut, int(run.count)});
    }
    glBindVertexArray(0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glDisable(GL_BLEND); // the window's present pass and its controls set their own
    glDisable(GL_PROGRAM_POINT_SIZE);
}

} // namespace onlab
