// onlab render: the frames drawn (in a child when a user model is among the scene's models,
// cli/user_child.h), then written by this process: one image, a GIF, or a numbered sequence.
#include <cstdio>
#include <cstring>
#include <functional>
#include <optional>

#include "base/errors.h"
#include "base/files.h"
#include "base/format.h"
#include "cli/render_window.h"
#include "cli/shared_options.h"
#include "cli/sweep.h"
#include "cli/user_child.h"
#include "platform/headless.h"
#include "render/image_output.h"
#include "render/labels.h"
#include "render/renderer.h"
#include "render/report.h"
#include "scene/frame_plan.h"

namespace onlab {

namespace {

// The difference rows' figures in the image's metadata, in row order.
void add_difference_metadata(const FramePlan& plan, Metadata& metadata)
{
    if (plan.difference_rows.empty())
        return;
    const auto number = [](double v) { return format_text("%.6g", v); };
    const std::string unit = "pi Lr/(rho E0)";
    metadata.push_back({"difference_scale", number(plan.difference_scale) + " (" + unit +
                                                ", the heat map's top: white)"});
    for (const DifferenceRow& r : plan.difference_rows) {
        const std::string key = "difference_row" + std::to_string(r.row);
        metadata.push_back({key, r.name + " in " + unit +
                                     ", over the visible disc of every sphere of the row, on the "
                                     "double reference"});
        metadata.push_back({key + "_max", number(r.stats.max)});
        metadata.push_back({key + "_rms", number(r.stats.rms)});
        metadata.push_back({key + "_saturated", r.stats.max > plan.difference_scale
                                                    ? "yes (the max is beyond the heat map's top)"
                                                    : "no"});
    }
}

// One image as render writes it: drawn, labelled unless the scene says not, and its metadata.
struct Rendered {
    Image image;
    Metadata metadata;
    RenderInfo info;
};

// The scene planned once (scene/frame_plan.h): the renderer draws the plan, and the labels, the
// difference rows' figures and the metadata are read from it.
Rendered render_image(Renderer& renderer, const GridScene& scene, const std::string& platform)
{
    std::optional<LabelFont> font;
    if (scene.labels)
        font = render_label_font(renderer.width(), renderer.height());
    PlanOptions options;
    options.with_texts = true;
    options.difference_stats = true;
    options.font = font ? &*font : nullptr;
    const FramePlan plan = plan_frame(scene, renderer.frame(), options);
    Rendered out;
    out.image = renderer.render(plan, &out.info);
    if (plan.labels)
        draw_labels(out.image, *plan.labels);
    std::string luts;
    for (const std::string& lut : out.info.luts)
        luts += (luts.empty() ? "" : " + ") + lut;
    out.metadata = {{"models", plan.models_text},
                    {"sigmas", plan.sigmas_text + " (facet slope standard deviation, radians)"},
                    {"light", plan.light_text},
                    {"rho", format_number(plan.rho.y)},
                    {"irradiance", "pi (a Lambert surface facing the light shows rho)"},
                    {"renderer", platform},
                    {"sphere_segments", std::to_string(out.info.sphere_segments)},
                    {"luts", luts.empty() ? "none" : luts}};
    if (plan.roughness_unit == RoughnessUnit::r) {
        std::string rs;
        for (double sigma : plan.sigmas)
            rs += format_text("%s%.6g", rs.empty() ? "" : ",", fon_r_of_sigma(sigma));
        out.metadata.push_back({"roughness_r", rs + " (r in [0, 1], docs/roughness.md)"});
    }
    if (!plan.caption.empty())
        out.metadata.push_back({"caption", plan.caption});
    add_difference_metadata(plan, out.metadata);
    return out;
}

// What the parent writes of one frame: the image, its metadata, and what --report and the last
// line say of the renderer.
struct FrameOut {
    Image image;
    Metadata metadata;
    std::string renderer, report;
};
using TakeFrame = std::function<void(FrameOut&&)>;

// Every frame of the job (one, or the sweep's) drawn through one renderer, handed to `take` in
// order.
void draw_frames(const RenderJob& job, const RenderArgs& a, platform::HeadlessPlatform kind,
                 const TakeFrame& take)
{
    const ShaderLibrary library(glsl_dir_or_default(a.glsl_dir));
    platform::HeadlessContext context(kind);
    // 8-bit output (PNG, GIF) needs no more than RGBA16F; an EXR keeps RGBA32F's floats
    // (render/renderer.h).
    RenderOptions options;
    options.user_limits = a.limits;
    if (const std::string ext = lower_extension(job.out); ext == ".png" || ext == ".gif")
        options.color_format = GL_RGBA16F;
    Renderer renderer = for_option(
        "--size", [&] { return Renderer(library, job.size.width, job.size.height, options); });
    const auto draw = [&](const GridScene& scene) {
        Rendered r = render_image(renderer, scene, context.description());
        take({std::move(r.image), std::move(r.metadata), r.info.renderer,
              render_report_json(r.info)});
    };
    if (a.sweep.empty())
        return draw(job.scene);
    const Sweep sweep = parse_sweep(a.sweep);
    for (int k = 0; k < sweep.frames; ++k)
        draw(sweep_frame(job.scene, sweep, k));
}

std::string encode_frame(const FrameOut& f)
{
    std::string out;
    put_field(out, std::to_string(f.image.width) + "x" + std::to_string(f.image.height));
    put_field(out, f.image.rgb.data(), f.image.rgb.size() * sizeof(float));
    put_field(out, f.renderer);
    put_field(out, f.report);
    for (const auto& [key, value] : f.metadata)
        put_field(out, key), put_field(out, value);
    return out;
}

FrameOut decode_frame(const std::string& bytes)
{
    FrameOut f;
    std::size_t at = 0;
    const std::optional<std::string> size = take_field(bytes, at), rgb = take_field(bytes, at),
                                     renderer = take_field(bytes, at),
                                     report = take_field(bytes, at);
    if (!size || !rgb || !renderer || !report ||
        std::sscanf(size->c_str(), "%dx%d", &f.image.width, &f.image.height) != 2 ||
        rgb->size() != std::size_t(f.image.width) * std::size_t(f.image.height) * 3 * sizeof(float))
        throw EnvironmentError("render: the child's frame came back malformed");
    f.renderer = *renderer;
    f.report = *report;
    f.image.rgb.resize(rgb->size() / sizeof(float));
    if (!rgb->empty())
        std::memcpy(f.image.rgb.data(), rgb->data(), rgb->size());
    while (std::optional<std::string> key = take_field(bytes, at)) {
        std::optional<std::string> value = take_field(bytes, at);
        if (!value)
            throw EnvironmentError("render: the child's frame came back malformed");
        f.metadata.emplace_back(std::move(*key), std::move(*value));
    }
    return f;
}

// The frames staged as they come: the image and --report, each frame of a numbered sequence, or
// a GIF's frames held for finish(), which renames every file together: one that cannot be
// written leaves none of the others.
class FrameWriter {
  public:
    FrameWriter(const RenderJob& job, const RenderArgs& a) : job_(job), a_(a) {}

    void operator()(FrameOut&& f)
    {
        renderer_ = f.renderer;
        if (a_.sweep.empty()) {
            write_image(outputs_, f.image, job_.out, f.metadata);
            // Renamed with the image: a report never describes an image that failed.
            stage_if_given(outputs_, a_.report, f.report);
        } else if (!sweep_is_gif(job_.out)) {
            write_image(outputs_, f.image, sweep_frame_path(job_.out, k_++), f.metadata);
        } else {
            metadata_ = std::move(f.metadata);
            frames_.push_back(std::move(f.image));
        }
    }

    // The GIF, once its frames are in; every file renamed; then the line saying what was written.
    void finish()
    {
        if (!a_.sweep.empty() && sweep_is_gif(job_.out)) {
            metadata_.back() = {"sweep", a_.sweep}; // the caption names one frame; the file all
            write_gif(outputs_, frames_, job_.out, metadata_, 6);
        }
        outputs_.commit();
        if (!a_.sweep.empty())
            std::fprintf(stderr, "onlab: wrote %s (%dx%d, sweep %s: %d frames)\n",
                         job_.out.string().c_str(), job_.size.width, job_.size.height,
                         a_.sweep.c_str(), parse_sweep(a_.sweep).frames);
        else
            std::fprintf(stderr, "onlab: wrote %s (%dx%d, %s)\n", job_.out.string().c_str(),
                         job_.size.width, job_.size.height, renderer_.c_str());
    }

  private:
    const RenderJob& job_;
    const RenderArgs& a_;
    Outputs outputs_;
    std::vector<Image> frames_;
    Metadata metadata_;
    std::string renderer_;
    int k_ = 0;
};

} // namespace

int run_render(const RenderArgs& a, const std::string& platform_name)
{
    const platform::HeadlessPlatform platform_kind = headless_platform(platform_name);
    const RenderJob job = render_job(a);
    const UserChild child = user_child(scene_models(job.scene), a.limits, a.timeout, "rendering");
    FrameWriter write(job, a);
    if (!child.isolated) {
        draw_frames(job, a, platform_kind, std::ref(write)); // each written as it is drawn
    } else {
        // The child draws every frame and sends them back; this process writes them, so that a
        // child that dies leaves no file behind, whole or part.
        const std::string bytes = run_isolated(
            [&] {
                // Reserved whole: a string that doubles as it grows would hold twice the frames.
                const std::size_t frames = a.sweep.empty() ? 1 : parse_sweep(a.sweep).frames;
                std::string out;
                out.reserve(frames * (std::size_t(job.size.width) * job.size.height * 12 + 65536));
                draw_frames(job, a, platform_kind,
                            [&](FrameOut&& f) { put_field(out, encode_frame(f)); });
                return out;
            },
            child.limits);
        std::size_t at = 0;
        while (const std::optional<std::string> frame = take_field(bytes, at))
            write(decode_frame(*frame));
    }
    write.finish();
    return 0;
}

} // namespace onlab
