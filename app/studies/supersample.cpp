// The supersampled CPU reference and the image error against it.
#include "studies/supersample.h"

#include <algorithm>
#include <cmath>

#include "base/numbers.h"

namespace onlab {

namespace {

// Where a pixel centre (bottom-up coordinates) lies against the spheres: near a rim, inside or
// near some disc, or on the background only.
enum class Place { background, inside, silhouette };

Place place_of(const std::vector<SphereDraw>& draws, double px, double py)
{
    Place place = Place::background;
    for (const SphereDraw& d : draws) {
        const double dist = std::hypot(px - d.center_px.x, py - d.center_px.y);
        if (std::abs(dist - d.radius_px) < 1)
            return Place::silhouette;
        if (dist < d.radius_px)
            place = Place::inside;
    }
    return place;
}

// pi * the reference of the last sphere at (x, y), or the background.
glm::dvec3 shade_at(const std::vector<SphereDraw>& draws, const glm::dvec3& light, double x,
                    double y)
{
    for (auto d = draws.rbegin(); d != draws.rend(); ++d) {
        const double nx = (x - d->center_px.x) / d->radius_px;
        const double ny = (y - d->center_px.y) / d->radius_px;
        const double r2 = nx * nx + ny * ny;
        if (r2 >= 1)
            continue;
        const glm::dvec3 n(nx, ny, std::sqrt(1 - r2));
        glm::dvec3 c;
        for (int k = 0; k < 3; ++k)
            c[k] = k > 0 && d->rho[k] == d->rho[k - 1]
                       ? c[k - 1]
                       : kPi * evaluate(d->model, n, light, {0, 0, 1}, d->sigma, d->rho[k]);
        return c;
    }
    return glm::dvec3(Renderer::kBackground);
}

} // namespace

Image supersampled_reference(const std::vector<SphereDraw>& draws, const glm::dvec3& light,
                             int width, int height, int n)
{
    Image image{width, height,
                std::vector<float>(size_t(width) * height * 3, Renderer::kBackground)};
    for (int y = 0; y < height; ++y) {
        const double py = height - 1 - y; // the layout's bottom-up rows
        for (int x = 0; x < width; ++x) {
            if (place_of(draws, x + 0.5, py + 0.5) == Place::background)
                continue;
            glm::dvec3 sum(0);
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i)
                    sum += shade_at(draws, light, x + (i + 0.5) / n, py + (j + 0.5) / n);
            for (int c = 0; c < 3; ++c)
                image.rgb[(size_t(y) * width + x) * 3 + c] = float(sum[c] / (n * n));
        }
    }
    return image;
}

ImageError image_error(const Image& image, const Image& reference,
                       const std::vector<SphereDraw>& draws)
{
    ImageError e;
    double sum = 0, silhouette_sum = 0;
    for (int y = 0; y < image.height; ++y) {
        for (int x = 0; x < image.width; ++x) {
            const Place place = place_of(draws, x + 0.5, image.height - 1 - y + 0.5);
            if (place == Place::background)
                continue;
            const size_t i = (size_t(y) * image.width + x) * 3;
            double worst = 0;
            for (int c = 0; c < 3; ++c) {
                const double d = std::abs(double(image.rgb[i + c]) - reference.rgb[i + c]);
                worst = std::max(worst, std::isfinite(d) ? d : INFINITY);
                sum += d * d;
                if (place == Place::silhouette)
                    silhouette_sum += d * d;
            }
            e.max = std::max(e.max, worst);
            ++e.pixels;
            if (place == Place::silhouette) {
                e.silhouette_max = std::max(e.silhouette_max, worst);
                ++e.silhouette_pixels;
            }
        }
    }
    e.rms = e.pixels ? std::sqrt(sum / (3.0 * e.pixels)) : 0;
    e.silhouette_rms =
        e.silhouette_pixels ? std::sqrt(silhouette_sum / (3.0 * e.silhouette_pixels)) : 0;
    return e;
}

} // namespace onlab
