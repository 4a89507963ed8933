// Strict reading of scene files with nlohmann::json, every error naming the field's path.
#include "scene/scene_file.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/errors.h"
#include "base/files.h"
#include "base/parse.h"

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace onlab {

namespace {

class Reader {
  public:
    Reader(const fs::path& file, const std::vector<fs::path>& model_dirs)
        : file_(file.string()), folder_(file.parent_path())
    {
        std::error_code error;
        roots_.push_back(fs::canonical(folder_.empty() ? fs::path(".") : folder_, error));
        if (error) // no folder to confine to: every file: model is refused
            roots_.clear();
        for (const fs::path& dir : model_dirs) {
            const fs::path root = fs::canonical(dir, error);
            if (!error)
                roots_.push_back(root);
        }
    }

    [[noreturn]] void fail(const std::string& path, const std::string& what,
                           const json* value = nullptr) const
    {
        std::string text = path + ": " + what;
        if (value)
            text += " (" + value->dump().substr(0, 60) + ")";
        throw UsageError(file_ + ": " + printable(text));
    }

    void keys(const json& object, const std::string& path,
              const std::set<std::string>& allowed) const
    {
        if (!object.is_object())
            fail(path, "expected an object", &object);
        for (const auto& item : object.items())
            if (!allowed.count(item.key()))
                fail(path + "." + item.key(),
                     "unknown key" + did_you_mean(item.key(), {allowed.begin(), allowed.end()}),
                     &item.value());
    }

    double number(const json& v, const std::string& path, double lo, double hi) const
    {
        if (!v.is_number())
            fail(path, "expected a number", &v);
        const double d = v.get<double>();
        if (!std::isfinite(d) || d < lo || d > hi) {
            std::ostringstream range;
            range << "must be within [" << lo << ", " << hi << "]";
            fail(path, range.str(), &v);
        }
        return d;
    }

    int whole(const json& v, const std::string& path, int lo, int hi) const
    {
        const double d = number(v, path, lo, hi);
        if (d != std::floor(d))
            fail(path, "expected a whole number", &v);
        return int(d);
    }

    bool boolean(const json& v, const std::string& path) const
    {
        if (!v.is_boolean())
            fail(path, "expected true or false", &v);
        return v.get<bool>();
    }

    glm::dvec3 albedo(const json& v, const std::string& path) const
    {
        if (v.is_number()) {
            const double r = number(v, path, 0, 1);
            return {r, r, r};
        }
        if (!v.is_array() || v.size() != 3)
            fail(path, "expected an albedo in [0, 1] or [r, g, b]", &v);
        return {number(v[0], path + "[0]", 0, 1), number(v[1], path + "[1]", 0, 1),
                number(v[2], path + "[2]", 0, 1)};
    }

    Model model(const json& v, const std::string& path, const json* lut,
                const std::string& lut_path) const
    {
        if (!v.is_string())
            fail(path, "expected a model name", &v);
        Model m;
        try {
            m = parse_model(v.get<std::string>());
        } catch (const UsageError& e) {
            fail(path, e.what());
        }
        if (m.is_user())
            m.user_file = confined(m.user_file, path);
        if (lut && boolean(*lut, lut_path)) {
            if (!m.has_lut_mode())
                fail(lut_path, m.name() + " has no lookup-table mode", lut);
            m.lut = true;
        }
        return m;
    }

  private:
    // A file: model's PATH, read from the scene's folder, kept only if it (links resolved) is a
    // file there or in an --allow-models folder, as check keeps a shader's includes in its folder.
    // The refusal is the same whether the file is missing or lies elsewhere: a scene from a
    // stranger learns nothing of the files outside (/etc/shadow exists or not).
    std::string confined(const std::string& written, const std::string& path) const
    {
        const std::string shown = "'file:" + cut_text(written, 200) + "'";
        const fs::path given(written);
        if (const std::string part = hidden_part(given); !part.empty())
            fail(path, shown + ": a hidden file or folder (" + cut_text(part, 40) + "), refused");
        const fs::path joined = (given.is_absolute() ? given : folder_ / given).lexically_normal();
        std::error_code error;
        const fs::path real = fs::canonical(joined, error);
        bool inside = false;
        for (const fs::path& root : roots_)
            inside = inside || (!error && is_inside(real, root) &&
                                hidden_part(real.lexically_relative(root)).empty());
        if (!inside)
            fail(path, shown + ": no such shader in the scene's folder (links resolved) or an "
                               "--allow-models folder");
        return joined.string();
    }

    std::string file_;
    fs::path folder_; // the scene file's folder, as given: file: models are read from it
    std::vector<fs::path> roots_; // canonical: that folder, then each --allow-models folder
};

// Each section of the format, in the order of scenes/README.md.

json parse_document(std::istream& in, const fs::path& file)
{
    try {
        return json::parse(in);
    } catch (const json::parse_error& e) {
        throw UsageError(file.string() + ": not valid JSON: " + printable(e.what()));
    } catch (const json::out_of_range& e) {
        // A number beyond double's range (1e400) is valid JSON that nlohmann refuses to hold:
        // the user's input all the same (found by tests/fuzz/fuzz_scene).
        throw UsageError(file.string() + ": a number out of range: " + printable(e.what()));
    }
}

void read_light(const Reader& r, const json& l, GridScene& scene)
{
    r.keys(l, "$.light", {"theta_deg", "phi_deg"});
    if (l.contains("theta_deg"))
        scene.light_theta_deg = r.number(l["theta_deg"], "$.light.theta_deg", 0, 180);
    if (l.contains("phi_deg"))
        scene.light_phi_deg = r.number(l["phi_deg"], "$.light.phi_deg", -360, 360);
}

void read_camera(const Reader& r, const json& c, GridScene& scene)
{
    r.keys(c, "$.camera", {"yaw_deg", "pitch_deg"});
    if (c.contains("yaw_deg"))
        scene.camera_yaw_deg = r.number(c["yaw_deg"], "$.camera.yaw_deg", -360, 360);
    if (c.contains("pitch_deg"))
        scene.camera_pitch_deg = r.number(c["pitch_deg"], "$.camera.pitch_deg", -89, 89);
}

// A row is a model name or {"model": name, "lut": bool}.
Model read_row(const Reader& r, const json& row, const std::string& path)
{
    if (!row.is_object())
        return r.model(row, path, nullptr, "");
    r.keys(row, path, {"model", "lut"});
    if (!row.contains("model"))
        r.fail(path + ".model", "missing");
    return r.model(row["model"], path + ".model", row.contains("lut") ? &row["lut"] : nullptr,
                   path + ".lut");
}

void read_grid(const Reader& r, const json& o, const std::string& path, GridScene& scene)
{
    r.keys(o, path, {"type", "rows", "sigmas", "rho"});
    if (scene.grid)
        r.fail(path, "a scene has at most one grid");
    scene.grid = true;
    if (!o.contains("rows") || !o["rows"].is_array() || o["rows"].empty())
        r.fail(path + ".rows", "expected a non-empty list of models",
               o.contains("rows") ? &o["rows"] : nullptr);
    for (size_t k = 0; k < o["rows"].size(); ++k)
        scene.rows.push_back(read_row(r, o["rows"][k], path + ".rows[" + std::to_string(k) + "]"));
    if (!o.contains("sigmas") || !o["sigmas"].is_array() || o["sigmas"].empty())
        r.fail(path + ".sigmas", "expected a non-empty list of sigma (radians)",
               o.contains("sigmas") ? &o["sigmas"] : nullptr);
    for (size_t k = 0; k < o["sigmas"].size(); ++k)
        scene.sigmas.push_back(
            r.number(o["sigmas"][k], path + ".sigmas[" + std::to_string(k) + "]", 0, kMaxSigma));
    if (o.contains("rho"))
        scene.rho = r.albedo(o["rho"], path + ".rho");
}

FreeSphere read_sphere(const Reader& r, const json& o, const std::string& path,
                       const fs::path& file)
{
    r.keys(o, path, {"type", "center", "radius", "material"});
    FreeSphere s;
    if (!o.contains("center") || !o["center"].is_array() || o["center"].size() != 2)
        r.fail(path + ".center", "expected [x, y] in [0, 1] of the image, y down",
               o.contains("center") ? &o["center"] : nullptr);
    s.center = {r.number(o["center"][0], path + ".center[0]", 0, 1),
                r.number(o["center"][1], path + ".center[1]", 0, 1)};
    if (!o.contains("radius"))
        r.fail(path + ".radius", "missing (a fraction of the image height)");
    s.radius = r.number(o["radius"], path + ".radius", 1e-4, 1);
    if (!o.contains("material"))
        r.fail(path + ".material", "missing");
    const json& m = o["material"];
    const std::string mp = path + ".material";
    r.keys(m, mp, {"model", "sigma", "rho", "lut"});
    if (!m.contains("model"))
        r.fail(mp + ".model", "missing");
    s.model =
        r.model(m["model"], mp + ".model", m.contains("lut") ? &m["lut"] : nullptr, mp + ".lut");
    s.sigma = m.contains("sigma") ? r.number(m["sigma"], mp + ".sigma", 0, kMaxSigma) : 0.0;
    s.rho = m.contains("rho") ? r.albedo(m["rho"], mp + ".rho") : glm::dvec3(0.8);
    s.why = file.filename().string() + " " + path.substr(2);
    return s;
}

void read_objects(const Reader& r, const json& doc, const fs::path& file, GridScene& scene)
{
    if (!doc.contains("objects") || !doc["objects"].is_array() || doc["objects"].empty())
        r.fail("$.objects", "expected a non-empty list of objects",
               doc.contains("objects") ? &doc["objects"] : nullptr);
    const json& objects = doc["objects"];
    for (size_t i = 0; i < objects.size(); ++i) {
        const std::string path = "$.objects[" + std::to_string(i) + "]";
        const json& o = objects[i];
        if (!o.is_object() || !o.contains("type") || !o["type"].is_string())
            r.fail(path, "expected an object with a \"type\" of \"grid\" or \"sphere\"", &o);
        const std::string type = o["type"];
        if (type == "grid")
            read_grid(r, o, path, scene);
        else if (type == "sphere")
            scene.spheres.push_back(read_sphere(r, o, path, file));
        else
            r.fail(path + ".type", "expected \"grid\" or \"sphere\"", &o["type"]);
    }
}

// The scene files in `dir`, by name, sorted; none if it cannot be listed.
std::vector<std::string> scenes_in(const fs::path& dir)
{
    std::vector<std::string> names;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec))
        if (entry.path().extension() == ".json")
            names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

} // namespace

fs::path find_scene(const fs::path& given)
{
    std::error_code ec;
    const bool bare = !given.empty() && given == given.filename();
    if (fs::exists(given, ec) || !bare)
        return given;
    const fs::path installed = default_scenes_dir() / given;
    return fs::exists(installed, ec) ? installed : given;
}

GridScene load_scene(const fs::path& given, const std::vector<fs::path>& model_dirs)
{
    const fs::path file = find_scene(given);
    const std::string cannot = "cannot read scene '" + printable(given.string()) + "': ";
    std::error_code ec;
    const fs::file_status status = fs::status(file, ec);
    if (status.type() == fs::file_type::not_found) {
        if (given != given.filename())
            throw UsageError(cannot + "no such file");
        const fs::path dir = default_scenes_dir();
        throw UsageError(cannot + "no such file, here or in " + printable(dir.string()) +
                         did_you_mean(given.string(), scenes_in(dir)));
    }
    if (status.type() == fs::file_type::directory) {
        const std::vector<std::string> names = scenes_in(file);
        throw UsageError(cannot + "it is a directory" +
                         (names.empty() ? std::string(" (a scene is one .json file)")
                                        : " (a scene is one .json file, such as '" +
                                              printable((file / names[0]).string()) + "')"));
    }
    errno = 0; // what the open sets is the reason
    std::ifstream in(file);
    if (!in)
        throw UsageError(cannot + (errno ? std::strerror(errno) : "it cannot be opened"));
    try {
        return parse_scene(in, file, model_dirs);
    } catch (const std::ios_base::failure& e) {
        // libstdc++'s filebuf throws on a read error (EIO, ...) whatever the stream's exception
        // mask: the file's fault, not onlab's. errno says it more plainly than e.what().
        throw UsageError(cannot + "a read error (" +
                         (errno ? std::string(std::strerror(errno)) : printable(e.what())) + ")");
    }
}

GridScene parse_scene(std::istream& in, const fs::path& file,
                      const std::vector<fs::path>& model_dirs)
{
    const Reader r(file, model_dirs);
    const json doc = parse_document(in, file);
    r.keys(doc, "$", {"description", "camera", "light", "objects", "labels", "lut_size"});
    if (doc.contains("description") && !doc["description"].is_string())
        r.fail("$.description", "expected a string (free text)", &doc["description"]);

    GridScene scene;
    scene.grid = false;
    scene.rows.clear();
    scene.sigmas.clear();
    scene.rows_origin = file.filename().string();
    if (doc.contains("light"))
        read_light(r, doc["light"], scene);
    if (doc.contains("camera"))
        read_camera(r, doc["camera"], scene);
    scene.labels = true; // as render draws its images, unless the file says otherwise
    if (doc.contains("labels"))
        scene.labels = r.boolean(doc["labels"], "$.labels");
    if (doc.contains("lut_size"))
        scene.lut_size = r.whole(doc["lut_size"], "$.lut_size", kMinLutSize, kMaxLutSize);
    read_objects(r, doc, file, scene);
    return scene;
}

fs::path default_scenes_dir() { return installed_or_source("scenes", ONLAB_SOURCE_SCENES_DIR); }

} // namespace onlab
