// Fitting the difference rows' colour bars with their figures, and the free spheres' labels.
#include <algorithm>
#include <cmath>
#include <optional>

#include "scene/label_fitter.h"

namespace onlab::detail {

namespace {

// A difference row's legend: its label (if it has one), centre and how far right it may reach.
struct LegendRow {
    int row;
    DifferenceStats stats;
    double centre, limit;
    std::optional<FittedLabel> label;
};

// The lines under the bar, most explicit first: the scale with its unit, the figures, and whether
// the heat map saturates (its max beyond the bar's top).
std::vector<std::string> legend_lines(int form, double scale, const DifferenceStats& s)
{
    const std::string top = format_number("%.3g", scale);
    const std::string max = "max " + format_number("%.3g", s.max);
    const std::string rms = "RMS " + format_number("%.3g", s.rms);
    const bool saturated = s.max > scale;
    std::vector<std::string> lines;
    if (form == 0) {
        lines = {"0 .. " + top + " pi Lr/(rho E0)", max + ", " + rms};
        if (saturated)
            lines.push_back("saturated: max > " + top);
    } else {
        lines = {"0 .. " + top};
        if (form == 1)
            lines.push_back(max + ", " + rms);
        else
            lines.insert(lines.end(), {max, rms});
        if (saturated)
            lines.push_back("saturated");
    }
    return lines;
}

// One row's legend in `form` at `size` added to the candidates: the row's label, the bar and the
// lines under it, as one block centred on the row. False if the bar has no room.
bool legend(const Fitter& f, double scale, const LegendRow& r, int form, int size,
            std::vector<FittedLabel>& labels, std::vector<ColourBar>& bars)
{
    const double x = f.out.left + 6;
    // Apart by more than the gap the fitting keeps, the saturation marker (1 px taller) too.
    const double h = std::max(3.0, std::round(0.5 * size)),
                 space = std::max(0.25 * size, kGap + 1.5);
    const bool saturated = r.stats.max > scale;
    const double marker = saturated ? h + 4 : 0; // the marker past the top, and its gap
    const double width = std::min(9.0 * size, r.limit - x - marker);
    if (width < 3.0 * size)
        return false;
    const std::vector<std::string> lines = legend_lines(form, scale, r.stats);
    std::vector<TextExtent> extents;
    double block = h;
    for (const std::string& line : lines) {
        extents.push_back(f.font.measure(line, size));
        block += space + extents.back().height;
    }
    const double label_h = r.label ? r.label->box.y1 - r.label->box.y0 : 0;
    block += r.label ? label_h + space : 0;
    double y = r.centre - 0.5 * block;
    if (r.label) {
        FittedLabel moved = *r.label;
        const double dy = y + 0.5 * label_h - moved.y;
        moved.y += dy, moved.box.y0 += dy, moved.box.y1 += dy;
        labels.push_back(moved);
        y += label_h + space;
    }
    ColourBar bar{r.row, {x, y, x + width, y + h}, saturated, {}};
    // A triangle's box past the bar's right end, pointing on beyond the top.
    bar.beyond = {bar.bar.x1 + 2, bar.bar.y0 - 1, bar.bar.x1 + 2 + h + 1, bar.bar.y1 + 1};
    bars.push_back(bar);
    y += h;
    for (size_t i = 0; i < lines.size(); ++i) {
        y += space;
        labels.push_back(
            f.text(lines[i], x, y + 0.5 * extents[i].height, false, size, LabelKind::legend));
        y += extents[i].height;
    }
    return true;
}

} // namespace

void fit_legends(Fitter& f, const GridScene& scene, const std::vector<SpherePlacement>& grid,
                 const StatsOfRow& stats)
{
    std::vector<int> shown = scene.difference_rows;
    std::sort(shown.begin(), shown.end());
    shown.erase(std::unique(shown.begin(), shown.end()), shown.end());
    std::vector<LegendRow> rows;
    for (int row : shown) {
        const auto s = std::find_if(grid.begin(), grid.end(), [&](const SpherePlacement& p) {
            return p.row == row && p.column == 0;
        });
        if (s == grid.end())
            continue;
        LegendRow r{row, stats(row), f.frame.height - s->center_px.y,
                    s->center_px.x - s->radius_px - kGap, std::nullopt};
        // The row's label moves up to make room: taken out while the legends are fitted.
        auto& placed = f.out.labels;
        const auto label = std::find_if(placed.begin(), placed.end(), [&](const FittedLabel& l) {
            return l.kind == LabelKind::row && std::abs(l.y - r.centre) < 0.5;
        });
        if (label != placed.end()) {
            r.label = *label;
            placed.erase(label);
        }
        rows.push_back(r);
    }
    if (rows.empty())
        return;
    // Smaller than the labels: no larger than the smallest row label over a legend.
    int top = std::max(f.font.min_size, int(std::lround(0.8 * f.font.size)));
    for (const LegendRow& r : rows)
        if (r.label)
            top = std::max(f.font.min_size, std::min(top, r.label->size));
    for (int form = 0; form < 3; ++form)
        for (int size = top; size >= f.font.min_size; --size) {
            std::vector<FittedLabel> labels;
            std::vector<ColourBar> bars;
            bool room = true;
            for (const LegendRow& r : rows)
                room = room && legend(f, scene.difference_scale, r, form, size, labels, bars);
            if (room && f.fits(labels, bars)) {
                f.place(labels, bars);
                return;
            }
        }
    for (const LegendRow& r : rows) // no room: the labels back where they were
        if (r.label)
            f.out.labels.push_back(*r.label);
    f.out.dropped += int(rows.size());
}

void fit_free_spheres(Fitter& f, const GridScene& scene)
{
    for (size_t i = 0; i < scene.spheres.size(); ++i) {
        const FreeSphere& s = scene.spheres[i];
        const Box b = f.out.free_spheres[i];
        const std::string sigma = format_number("%.2f", s.sigma);
        const std::string texts[] = {s.model.name() + ", sigma = " + sigma + " rad",
                                     s.model.name() + " sigma=" + sigma};
        const double cx = 0.5 * (b.x0 + b.x1), cy = 0.5 * (b.y0 + b.y1), gap = kGap + 1;
        // Below, above, right or left of the sphere at `size`; placed if one fits.
        const auto beside = [&](const std::string& text, int size, bool over_grid) {
            const TextExtent e = f.font.measure(text, size);
            const struct {
                double x, y;
                bool centred;
            } at[] = {{cx, b.y1 + gap + 0.5 * e.height, true},
                      {cx, b.y0 - gap - 0.5 * e.height, true},
                      {b.x1 + gap, cy, false},
                      {b.x0 - gap - e.width, cy, false}};
            for (const auto& p : at) {
                FittedLabel l = f.text(text, p.x, p.y, p.centred, size, LabelKind::sphere);
                l.backdrop = over_grid;
                if (f.fits({l}, {})) {
                    f.place({l}, {});
                    return true;
                }
            }
            return false;
        };
        bool placed = false;
        for (int over_grid = 0; over_grid < 2 && !placed; ++over_grid)
            for (const std::string& text : texts)
                for (int size = std::max(f.font.size, f.font.min_size);
                     size >= f.font.min_size && !placed; --size)
                    placed = beside(text, size, over_grid == 1);
        f.out.dropped += placed ? 0 : 1;
    }
}

} // namespace onlab::detail
