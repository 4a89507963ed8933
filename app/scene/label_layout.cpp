// Fitting the labels: candidate forms and sizes tried in order of legibility, the first that
// keeps clear of everything placed kept. The colour bars and the free spheres' labels are in
// label_legends.cpp.
#include "scene/label_layout.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "scene/label_fitter.h"

namespace onlab {

bool boxes_meet(const Box& a, const Box& b, double gap)
{
    return a.x0 < b.x1 + gap && b.x0 < a.x1 + gap && a.y0 < b.y1 + gap && b.y0 < a.y1 + gap;
}

namespace detail {

std::string format_number(const char* format, double value)
{
    char text[64];
    std::snprintf(text, sizeof text, format, value);
    return text;
}

FittedLabel Fitter::text(const std::string& s, double x, double y, bool centred, int size,
                         LabelKind kind) const
{
    const TextExtent e = font.measure(s, size);
    double x0 = centred ? x - 0.5 * e.width : x;
    if (centred) // over a column at the image's edge: moved in, not cut off
        x0 = std::max(std::min(x0, frame.width - e.width), out.left);
    const Box box{x0, y - 0.5 * e.height, x0 + e.width, y + 0.5 * e.height};
    return {s, centred ? x0 + 0.5 * e.width : x0, y, centred, size, kind, box};
}

std::string problem_with(const Box& b, LabelKind kind, bool backdrop, const FittedLabels& placed,
                         const Frame& frame, double gap)
{
    const double slack = 0.5; // the drawing side rounds positions to whole pixels
    const double left = std::min(frame.left_inset_px, 0.6 * frame.width);
    if (b.x0 < left - slack || b.x1 > frame.width + slack || b.y0 < -slack ||
        b.y1 > frame.height + slack)
        return "outside the image's free part";
    const bool free_label = kind == LabelKind::sphere;
    if (!free_label || !backdrop)
        for (const Box& s : placed.grid_spheres)
            if (boxes_meet(b, s, gap))
                return "on a grid sphere";
    if (free_label)
        for (const Box& s : placed.free_spheres)
            if (boxes_meet(b, s, gap))
                return "on a free sphere";
    return "";
}

bool Fitter::fits(const std::vector<FittedLabel>& labels, const std::vector<ColourBar>& bars) const
{
    std::vector<Box> boxes; // the candidates', to keep them apart from each other
    for (const FittedLabel& l : labels) {
        if (!problem_with(l.box, l.kind, l.backdrop, out, frame, kGap).empty())
            return false;
        boxes.push_back(l.box);
    }
    for (const ColourBar& c : bars) {
        for (int k = 0; k < (c.saturated ? 2 : 1); ++k) {
            const Box& b = k == 0 ? c.bar : c.beyond;
            if (!problem_with(b, LabelKind::legend, false, out, frame, kGap).empty())
                return false;
            boxes.push_back(b);
        }
    }
    for (size_t i = 0; i < boxes.size(); ++i) {
        for (size_t j = i + 1; j < boxes.size(); ++j)
            if (boxes_meet(boxes[i], boxes[j], kGap))
                return false;
        for (const FittedLabel& l : out.labels)
            if (boxes_meet(boxes[i], l.box, kGap))
                return false;
        for (const ColourBar& c : out.bars)
            if (boxes_meet(boxes[i], c.bar, kGap) ||
                (c.saturated && boxes_meet(boxes[i], c.beyond, kGap)))
                return false;
    }
    return true;
}

void Fitter::place(const std::vector<FittedLabel>& labels, const std::vector<ColourBar>& bars)
{
    out.labels.insert(out.labels.end(), labels.begin(), labels.end());
    out.bars.insert(out.bars.end(), bars.begin(), bars.end());
}

} // namespace detail

namespace {

using detail::Fitter;

// A box around a sphere placed with its centre from the bottom-left, in top-left pixels.
Box sphere_box(const glm::dvec2& centre, double radius, int height)
{
    const double y = height - centre.y;
    return {centre.x - radius, y - radius, centre.x + radius, y + radius};
}

// The columns' sigma above them: in full while that fits at 80% of the size or more, then shorter
// with the unit in a header, then every k-th column (counted from the last) at the largest size
// that fits. Column labels keep 8% of the distance to their neighbours free, to read apart.
void fit_columns(Fitter& f, const GridScene& scene, const std::vector<SpherePlacement>& grid)
{
    std::vector<double> xs;
    for (const SpherePlacement& s : grid)
        if (s.row == 0)
            xs.push_back(s.center_px.x);
    const int n = int(xs.size());
    if (n == 0)
        return;
    const double y = 0.5 * label_bands(f.frame.width, f.frame.height).y;
    struct Form {
        const char* format;
        bool header;
        int smallest;
    };
    const int top = std::max(f.font.size, f.font.min_size);
    const RoughnessUnit unit = scene.roughness_unit;
    std::vector<Form> forms{{unit == RoughnessUnit::r ? "r = %.2f" : "sigma = %.2f rad", false,
                             std::max(f.font.min_size, int(std::ceil(0.8 * top)))}};
    forms.push_back({"%.2f", true, f.font.min_size});
    const auto attempt = [&](const Form& form, int size, int k) {
        std::vector<FittedLabel> labels;
        if (form.header)
            labels.push_back(f.text(roughness_unit_header(unit), f.out.left + 6, y, false, size,
                                    LabelKind::header));
        std::vector<int> kept;
        for (int c = 0; c < n; ++c)
            if ((n - 1 - c) % k == 0)
                kept.push_back(c);
        for (size_t i = 0; i < kept.size(); ++i) {
            const int c = kept[i];
            const FittedLabel l =
                f.text(detail::format_number(form.format, in_unit(scene.sigmas[c], unit)), xs[c], y,
                       true, size, LabelKind::column);
            double room = f.frame.width;
            if (i > 0)
                room = std::min(room, xs[c] - xs[kept[i - 1]]);
            if (i + 1 < kept.size())
                room = std::min(room, xs[kept[i + 1]] - xs[c]);
            if (l.box.x1 - l.box.x0 > 0.92 * room)
                return false;
            labels.push_back(l);
        }
        if (!f.fits(labels, {}))
            return false;
        f.place(labels, {});
        f.out.abbreviated = form.header;
        f.out.dropped += n - int(kept.size());
        return true;
    };
    for (const Form& form : forms)
        for (int size = top; size >= form.smallest; --size)
            if (attempt(form, size, 1))
                return;
    for (int k = 2; k <= n; ++k)
        for (int size = top; size >= f.font.min_size; --size)
            if (attempt(forms.back(), size, k))
                return;
    f.out.dropped += n;
}

// Each row's model beside it at the largest size that fits there (a long name does not shrink the
// others); where not even the smallest size does, in a shorter form, or cut short with "..".
void fit_rows(Fitter& f, const GridScene& scene, const std::vector<SpherePlacement>& grid)
{
    const double x = f.out.left + 6;
    const int top = std::max(f.font.size, f.font.min_size);
    for (const SpherePlacement& s : grid) {
        if (s.column != 0)
            continue;
        const double y = f.frame.height - s.center_px.y;
        // A difference row's names its reference: "|a - b|", or without the bars for room.
        const Model& model = scene.rows[s.row];
        std::vector<std::string> names{model.name()};
        if (model.is_user()) // file:PATH's shorter form: the file's name alone
            names.push_back("file:" + std::filesystem::path(model.user_file).filename().string());
        if (scene.shows_difference(s.row)) { // each form with the bars, then without
            std::vector<std::string> differences;
            for (const std::string& name : names) {
                const std::string d = name + " - " + scene.difference_reference.name();
                differences.insert(differences.end(), {"|" + d + "|", d});
            }
            names = differences;
        }
        std::vector<FittedLabel> tries;
        for (const std::string& name : names)
            for (int size = top; size >= f.font.min_size; --size)
                tries.push_back(f.text(name, x, y, false, size, LabelKind::row));
        const std::string& last = names.back();
        for (size_t keep = last.size() - 1; keep >= 3 && keep < last.size(); --keep)
            tries.push_back(
                f.text(last.substr(0, keep) + "..", x, y, false, f.font.min_size, LabelKind::row));
        const auto fit = std::find_if(tries.begin(), tries.end(),
                                      [&](const FittedLabel& l) { return f.fits({l}, {}); });
        if (fit != tries.end())
            f.place({*fit}, {});
        else
            ++f.out.dropped;
    }
}

} // namespace

FittedLabels fit_labels(const GridScene& scene, const Frame& frame, const LabelFont& font,
                        const StatsOfRow& stats)
{
    FittedLabels out;
    out.left = std::min(frame.left_inset_px, 0.6 * frame.width);
    std::vector<SpherePlacement> grid;
    if (scene.grid && !scene.rows.empty() && !scene.sigmas.empty())
        grid = layout_grid(scene, frame);
    for (const SpherePlacement& s : grid)
        out.grid_spheres.push_back(sphere_box(s.center_px, s.radius_px, frame.height));
    for (const FreeSphere& s : scene.spheres)
        out.free_spheres.push_back(
            sphere_box({s.center.x * frame.width, (1.0 - s.center.y) * frame.height},
                       s.radius * frame.height, frame.height));
    Fitter f{frame, font, out};
    fit_columns(f, scene, grid);
    fit_rows(f, scene, grid);
    if (!grid.empty())
        detail::fit_caption(f, scene);
    detail::fit_legends(f, scene, grid, stats);
    detail::fit_free_spheres(f, scene);
    return out;
}

std::vector<std::string> label_problems(const FittedLabels& fitted, const Frame& frame)
{
    struct Item {
        Box box;
        LabelKind kind;
        bool backdrop;
        std::string name;
    };
    std::vector<Item> items;
    for (const FittedLabel& l : fitted.labels)
        items.push_back({l.box, l.kind, l.backdrop, "'" + l.text + "'"});
    for (const ColourBar& c : fitted.bars) {
        items.push_back(
            {c.bar, LabelKind::legend, false, "row " + std::to_string(c.row) + "'s bar"});
        if (c.saturated)
            items.push_back({c.beyond, LabelKind::legend, false,
                             "row " + std::to_string(c.row) + "'s saturation marker"});
    }
    std::vector<std::string> problems;
    for (size_t i = 0; i < items.size(); ++i) {
        const std::string p =
            detail::problem_with(items[i].box, items[i].kind, items[i].backdrop, fitted, frame, 0);
        if (!p.empty())
            problems.push_back(items[i].name + ": " + p);
        for (size_t j = i + 1; j < items.size(); ++j)
            if (boxes_meet(items[i].box, items[j].box))
                problems.push_back(items[i].name + " meets " + items[j].name);
    }
    return problems;
}

bool window_starts_collapsed(int width, int height) { return width < 1000 || height < 560; }

double window_left_inset(bool collapsed)
{
    return 10 + (collapsed ? kCollapsedPanelWidthPx : kPanelWidthPx) + 10;
}

} // namespace onlab
