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
#include "render/lut_texture.h"
#include "render/program_key.h"
#include "render/sphere_mesh.h"
#include "scene/frame_plan.h"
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

    // Draws the plan into the framebuffer, reads nothing back (the benchmark times this with
    // glFinish). The plan is made for frame(); the scene's form plans it first.
    void draw(const FramePlan& plan, RenderInfo* info = nullptr);
    void draw(const GridScene& scene, RenderInfo* info = nullptr);
    Image read_color();
    // RGBA per pixel: the unit normal shaded with and sigma; alpha 0 where no sphere was drawn.
    std::vector<float> read_inputs();

    Image render(const GridScene& scene, RenderInfo* info = nullptr)
    {
        draw(scene, info);
        return read_color();
    }
    Image render(const FramePlan& plan, RenderInfo* info = nullptr)
    {
        draw(plan, info);
        return read_color();
    }
    // What a plan for this renderer is laid out in: its size and left inset.
    Frame frame() const { return {width_, height_, left_inset_px_}; }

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
        GLint viewport_px, light_dir, difference_scale, irradiance, model, use_lut, sigma, r09, r13,
            r33, r57, fon_r, fon_a, rho, center_px, radius_px, over_background, points, grid,
            grid_rho_columns;
    };
    // The texture unit of the tiles' table of sigmas: past the plan's tables, which take the
    // units from 0 in their order.
    static constexpr int kColumnSigmasUnit = 8;
    const SphereProgram& program_for(const ProgramKey& key); // compiled on first use
    SphereProgram build_program(const ProgramKey& key, const std::vector<UserShader>& users) const;
    // The plan's user models loaded, each file on its first use, and the difference view's
    // refusals thrown: the step before any key is made.
    void load_users(const FramePlan& plan);
    // The program that draws a run; with `tiles`, the one that draws tiles. Loads nothing.
    ProgramKey program_key(const ShadingRun& run, const FramePlan& plan, bool tiles) const;
    std::vector<std::string> defines_for(const ProgramKey& key) const;
    std::string program_name(const ProgramKey& key) const;
    const UserShader* user_of(const ProgramKey& key) const
    {
        return key.is_user() ? &user_shaders_[size_t(key.user)] : nullptr;
    }
    void allocate();

    // What one frame drew, for RenderInfo.
    struct MeshCount {
        int vertices = 0, spheres = 0;
    };
    struct FrameUse {
        std::vector<ProgramKey> keys;    // programs, in first-use order
        std::map<int, MeshCount> meshes; // by segment count
        size_t vertices_drawn = 0;
        struct Draw {
            ProgramKey key;
            bool lut;
            int instances;
        };
        std::vector<Draw> draws; // the impostors': one per instanced call
        bool points = false;     // the impostors drawn as points, not quads
        bool tiles = false;      // as tiles
        size_t instance_bytes = 0;
        size_t tile_table_bytes = 0; // the tiles' table of sigmas
    };
    // The plan's tables uploaded where they are not yet, each kept for the next frame while its
    // sampler reads the same table.
    void prepare_tables(const FramePlan& plan);
    const LutTexture& table_for(const TableSpec& spec) const;
    void begin_frame(const FramePlan& plan);
    void set_frame_uniforms(const SphereProgram& p, const ProgramKey& key,
                            const FramePlan& plan) const;
    // With a user model among the runs: a Watchdog on the frame (options_.user_limits's
    // eval_seconds), started once every program is compiled.
    std::unique_ptr<Watchdog> user_frame_watchdog(const FramePlan& plan, bool tiles);
    void fill_user_info(RenderInfo& info, const FramePlan& plan,
                        const std::vector<ProgramKey>& keys) const;
    void draw_meshes(const FramePlan& plan, FrameUse& use);
    void draw_sphere(const SphereProgram& p, const SphereDraw& d, FrameUse& use);
    void draw_impostors(const FramePlan& plan, bool tiles, FrameUse& use);
    // Binds what the frame draws from, and returns its bytes: the tiles' table of the columns'
    // sigmas (sphere.frag's onlab_column_sigmas, a texture), or every sphere's instance
    // attributes.
    size_t bind_tiles(const FramePlan& plan);
    size_t bind_instances(const std::vector<SphereDraw>& draws);
    // The spheres [first, first + count) of the grid's order, one program's, as tiles.
    void draw_tiles(const SphereProgram& p, const FramePlan& plan, const GridCells& cells,
                    size_t first, size_t count);
    void set_material_switches(const SphereProgram& p, const Model& model) const;
    size_t framebuffer_bytes() const;
    void fill_info(RenderInfo& info, const FramePlan& plan, const FrameUse& use) const;

    ShaderLibrary library_;
    int width_, height_;
    double left_inset_px_ = 0;
    RenderOptions options_;
    std::map<ProgramKey, SphereProgram> programs_;
    std::vector<UserShader> user_shaders_; // in first-use order; each file loaded once
    gl::Object draw_fbo_, draw_color_, inputs_color_, resolve_fbo_, resolve_texture_;
    std::unique_ptr<gl::Program> present_program_;
    gl::Object present_vao_;
    std::map<int, std::unique_ptr<SphereMesh>> meshes_; // by segment count
    gl::Object impostor_vao_, instance_buffer_;         // the impostors' (made on first use)
    float largest_point_px_ = 1;                        // GL_POINT_SIZE_RANGE's top, with them
    gl::Object tile_vao_, tile_sigmas_, tile_texture_;  // the tiles' (made on first use)
    struct Table {
        TableSpec spec;
        LutTexture texture;
    };
    std::vector<Table> tables_; // one per sampler a plan has named, the last table it read
};

} // namespace onlab
