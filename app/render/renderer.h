// The forward renderer: draws a GridScene into its own float framebuffer and reads back linear
// radiance. Takes a current GL context and a size, never a window. By default every sphere is a
// ray-cast impostor (one instanced point per sphere, or quad where a sphere is wider than a point
// can be, the exact normal per pixel, analytic coverage at the silhouette, single-sampled; a grid
// of small spheres as tiles, a triangle per rectangle of cells); the tessellated mesh under MSAA
// stays selectable.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "gl/gl.h"
#include "gl/shader_source.h"
#include "render/sphere_mesh.h"
#include "scene/layout.h"
#include "scene/scene.h"
#include "user/user_shader.h"

namespace onlab {

class Watchdog;

// Linear RGB radiance (E0 = pi, so a Lambert surface facing the light shows rho), top row first.
struct Image {
    int width = 0, height = 0;
    std::vector<float> rgb; // width * height * 3
};

// What was drawn and what it took, for image metadata and --report.
struct RenderInfo {
    std::string models, sigmas, light, renderer;
    int sphere_segments = 0;       // of the first sphere
    std::vector<std::string> luts; // the lookup textures in use: none unless a +lut row is drawn
    struct Texture {
        std::string description;
        int size;
        const char* format; // "R32F", "R16F", "RGBA32F", ...
        size_t bytes;
    };
    std::vector<Texture> textures;
    struct ProgramUse {
        std::string name;
        std::vector<std::string> defines;
    };
    std::vector<ProgramUse> programs; // the sphere programs in use, with their variant defines
    struct MeshUse {
        int segments, vertices, spheres;
    };
    std::vector<MeshUse> meshes; // the mesh geometry's
    size_t vertices_drawn = 0;
    std::string geometry;  // how the spheres were drawn, and into what
    std::string primitive; // of that: "points", "quads", "tiles" or "mesh"
    struct DrawUse {       // the impostor geometry's: one instanced draw per run of a program (as
                           // tiles, a draw per rectangle of the run's cells)
        std::string program;
        int instances; // the run's spheres
    };
    std::vector<DrawUse> draws;
    size_t instance_bytes = 0;         // the per-instance buffer's (none as tiles: textures)
    size_t framebuffer_bytes = 0;      // every colour target's, resolve included
    std::vector<SphereDraw> materials; // every sphere's resolved material, and why
    // A user model's program (file:PATH): the files in it and the @param values it drew with.
    struct UserProgram {
        std::string model;              // file:PATH
        std::vector<std::string> files; // the user's file, then its includes, as messages name them
        std::vector<UserParam> params;  // value: the one drawn with (--param's, else the default)
        std::vector<bool> given;        // per param: set by --param (or a slider), not its default
        std::string note; // how it was compiled (its own program whatever the dispatch)
    };
    std::vector<UserProgram> user_programs;
};

struct SinTanLut;
struct FullLut;
struct VolumeLut;

// How the sphere shader picks its model: one program per model and LUT switch, both compile-time
// constants (only the code a draw runs is compiled), or the chapter's one program with the model
// and the LUT switch uniforms.
enum class Dispatch { per_model, uniform_switch };

// How a sphere reaches the pixels: a screen-aligned quad per sphere ray-cast in the fragment
// shader (instanced, single-sampled, analytic coverage), or the tessellated UV sphere drawn one
// call per sphere under MSAA (the earlier renderer, kept for `bench --geometry mesh|both`).
enum class Geometry { impostor, mesh };

struct RenderOptions {
    Dispatch dispatch = Dispatch::per_model;
    int samples = 4; // the mesh's MSAA for smooth silhouettes; 1 draws straight into float targets.
                     // The impostor geometry is always single-sampled: its coverage is analytic.
    bool with_inputs = false; // a second float target with the normal and sigma each pixel was
                              // shaded with (the mesh needs samples = 1)
    std::vector<std::string> defines;     // added to every sphere program (the LUT study's)
    const SinTanLut* onlab_lut = nullptr; // replaces onlab's table (the LUT study's)
    GLenum lut_format = GL_R32F, lut_filter = GL_LINEAR;
    // The full model's table (else make_full_lut()) and the 3D one of ONLAB_FULL_LUT_3D: the
    // LUT study's.
    const FullLut* full_lut = nullptr;
    GLenum full_lut_format = GL_RGBA32F;
    const VolumeLut* volume_lut = nullptr;
    GLenum volume_lut_format = GL_RG16F;
    Geometry geometry = Geometry::impostor;
    // The impostors' colour target. RGBA16F halves the frame's memory traffic and is enough for
    // 8-bit output (PNG, the window): its relative step, 2^-11, is at least 17x finer than an
    // sRGB code's at every level (the test "RGBA16F ..." shows the PNGs agree). RGBA32F keeps what
    // the EXR output and the float read-back (radiometry, bench's accuracy) need. The mesh
    // geometry is always RGBA32F.
    GLenum color_format = GL_RGBA32F;
    // The impostors draw the grid as tiles where its cells are at most this many pixels wide (and
    // the scene is the grid alone): one triangle per rectangle of a program's cells, instead of
    // a point per sphere. 0: never. The default lies between the cell sizes where `bench
    // --scaling` finds points and tiles the cheaper (docs/tradeoff.md).
    double tile_cell_px = 40;
    // User models' bounds: their programs' compile + link (compile_seconds) and each draw of
    // theirs, finished (eval_seconds), run under a Watchdog (base/watchdog.h).
    UserLimits user_limits;
};

// Throws the one-line UsageError the renderer would for a user model (file:PATH) in one of the
// scene's difference rows or as their reference: the difference view compiles the reference into
// the row's program, and a user model's program holds no onlab BRDF code. For a refusal before
// any work.
void check_user_difference(const GridScene& scene);

class Renderer {
  public:
    static constexpr float kBackground =
        0.04f; // grey: an unlit limb (black) stays visible against it

    // Throws UsageError if the size is 0 or beyond what this GL allows.
    Renderer(const ShaderLibrary& library, int width, int height, RenderOptions options = {});

    // Draws into the framebuffer, reads nothing back (the benchmark times this with glFinish).
    void draw(const GridScene& scene, RenderInfo* info = nullptr);
    Image read_color();
    // RGBA per pixel: the unit normal shaded with and sigma; alpha 0 where no sphere was drawn.
    std::vector<float> read_inputs();

    Image render(const GridScene& scene, RenderInfo* info = nullptr)
    {
        draw(scene, info);
        return read_color();
    }

    // Draws the last image, sRGB-encoded, into the framebuffer bound now (a window's), at the
    // lower-left corner: how the window shows what the renderer drew.
    void present();

    // Compiles every program in use anew from the glsl directory, and the user models' files read
    // anew; on an error throws UsageError (glsl/<file>:<line>: ..., PATH:LINE: ... in a user's
    // file) and keeps the programs and the user shaders it had.
    void reload_programs();

    // The user models (file:PATH rows) drawn so far, loaded on first use: their @params for the
    // window's sliders. A user model is refused (UsageError) in a difference row or as the
    // difference view's reference: the reference is compiled into the row's program, which would
    // put onlab's BRDF code beside the user's.
    const std::vector<UserShader>& user_shaders() const { return user_shaders_; }
    // Every file of those shaders (the user's, and its includes), for hot reload to watch.
    std::vector<std::filesystem::path> user_files() const;

    // Reallocates the framebuffers; keeps the programs and tables (a window's resize).
    void resize(int width, int height);
    // Keep a band of this many pixels free on the left (the window's control panels).
    void set_left_inset(double px) { left_inset_px_ = px; }
    double left_inset() const { return left_inset_px_; }

    int width() const { return width_; }
    int height() const { return height_; }
    Geometry geometry() const { return options_.geometry; }
    // The framebuffer's samples per pixel: the mesh's MSAA, or 1 for impostors.
    int samples() const { return options_.geometry == Geometry::impostor ? 1 : options_.samples; }
    GLenum color_format() const
    {
        return options_.geometry == Geometry::impostor ? options_.color_format : GL_RGBA32F;
    }

  private:
    // A sphere program with its uniforms' locations, looked up once at link time (not per draw).
    struct SphereProgram {
        gl::Program program;
        GLint viewport_px, light_dir, view_dir, difference_scale, irradiance, model, use_lut, sigma,
            r09, r13, r33, r57, fon_r, fon_a, rho, center_px, radius_px, over_background, points,
            grid, grid_rho_columns;
    };
    const SphereProgram& program_for(int key); // compiled on first use
    SphereProgram build_program(int key, const std::vector<UserShader>& users) const;
    // Loads a user model's file on its first use. With `tiles`, the program that draws tiles.
    int program_key(const Model& model, const Model* reference, bool tiles);
    std::vector<std::string> defines_for(int key) const;
    std::string program_name(int key) const;
    // A user model's program key: kUserKey + its index in user_shaders_. Added to onlab's own
    // keys, kLutKey marks a per-model program compiled with the LUT switch on.
    // Added to either, kTileKey marks the program that draws tiles (ONLAB_TILES).
    static constexpr int kUserKey = 1 << 20;
    static constexpr int kLutKey = 10000;
    static constexpr int kTileKey = 1 << 28;
    static int untiled(int key) { return key & ~kTileKey; }
    static bool is_user_key(int key) { return untiled(key) >= kUserKey; }
    const UserShader* user_of(int key) const
    {
        return is_user_key(key) ? &user_shaders_[size_t(untiled(key) - kUserKey)] : nullptr;
    }
    void allocate();

    // Which tables this frame's spheres sample.
    struct LutUse {
        bool onlab, chapter, full;
    };
    // What one frame drew, for RenderInfo.
    struct FrameUse {
        std::vector<int> keys;                     // programs, in first-use order
        std::map<int, std::pair<int, int>> meshes; // segments -> (vertices, spheres)
        size_t vertices_drawn = 0;
        struct Draw {
            int key;
            bool lut;
            int instances;
        };
        std::vector<Draw> draws; // the impostors': one per instanced call
        bool points = false;     // the impostors drawn as points, not quads
        bool tiles = false;      // as tiles
        size_t instance_bytes = 0;
        size_t tile_table_bytes = 0; // the tiles' table of sigmas
    };
    LutUse prepare_luts(const GridScene& scene, const std::vector<SphereDraw>& draws);
    void prepare_full_lut();
    void begin_frame(const LutUse& luts);
    void set_frame_uniforms(const SphereProgram& p, int key, const GridScene& scene,
                            const glm::dvec3& light) const;
    // With a user model among the draws: a Watchdog on the frame (options_.user_limits's
    // eval_seconds), started once every program is compiled.
    std::unique_ptr<Watchdog> user_frame_watchdog(const GridScene& scene,
                                                  const std::vector<SphereDraw>& draws, bool tiles);
    void fill_user_info(RenderInfo& info, const GridScene& scene,
                        const std::vector<int>& keys) const;
    void draw_meshes(const GridScene& scene, const std::vector<SphereDraw>& draws,
                     const glm::dvec3& light, FrameUse& use);
    void draw_sphere(const SphereProgram& p, const SphereDraw& d, FrameUse& use);
    // The grid's cells where the impostors' scene is the grid alone and each sphere's square
    // lies within its cell (no two overlap), else none.
    std::optional<GridCells> separate_cells(const GridScene& scene,
                                            const std::vector<SphereDraw>& draws) const;
    void draw_impostors(const GridScene& scene, const std::vector<SphereDraw>& draws,
                        const std::optional<GridCells>& separate, bool tiles,
                        const glm::dvec3& light, FrameUse& use);
    // Binds what the frame draws from, and returns its bytes: the tiles' table of the columns'
    // sigmas (sphere.frag's onlab_column_sigmas, a texture), or every sphere's instance
    // attributes.
    size_t bind_tiles(const GridScene& scene);
    size_t bind_instances(const std::vector<SphereDraw>& draws);
    // The spheres [first, first + count) of the grid's order, one program's, as tiles.
    void draw_tiles(const SphereProgram& p, const GridScene& scene, const GridCells& cells,
                    size_t first, size_t count);
    void set_material_switches(const SphereProgram& p, const Model& model) const;
    size_t framebuffer_bytes() const;
    void fill_info(RenderInfo& info, const GridScene& scene, const std::vector<SphereDraw>& draws,
                   const LutUse& luts, const FrameUse& use) const;

    ShaderLibrary library_;
    int width_, height_;
    double left_inset_px_ = 0;
    RenderOptions options_;
    // By key: model id (or 99, the uniform-switch program), plus 100 * (reference id + 1) for the
    // difference view's programs, plus kLutKey for a per-model program with the LUT switch on; a
    // user model's, kUserKey + its index in user_shaders_; either plus kTileKey for tiles.
    std::map<int, SphereProgram> programs_;
    std::vector<UserShader> user_shaders_; // in first-use order; each file loaded once
    gl::Object draw_fbo_, draw_color_, inputs_color_, resolve_fbo_, resolve_texture_;
    std::unique_ptr<gl::Program> present_program_;
    gl::Object present_vao_;
    std::map<int, std::unique_ptr<SphereMesh>> meshes_; // by segment count
    gl::Object impostor_vao_, instance_buffer_;         // the impostors' (made on first use)
    float largest_point_px_ = 1;                        // GL_POINT_SIZE_RANGE's top, with them
    gl::Object tile_vao_, tile_sigmas_, tile_texture_;  // the tiles' (made on first use)
    gl::Object onlab_lut_, chapter_lut_;
    int onlab_lut_size_ = 0, chapter_lut_size_ = 0;
    GLenum onlab_lut_format_ = GL_R32F;
    std::string onlab_lut_description_, chapter_lut_description_;
    gl::Object full_lut_, volume_lut_; // the full model's, built on first use
    int full_lut_size_ = 0;
    std::string full_lut_description_;
};

} // namespace onlab
