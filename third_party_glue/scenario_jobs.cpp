// A Khronos Render Fidelity config (comparison/results/config.json of
// KhronosGroup/glTF-Render-Fidelity-Generator) as batch jobs, one per scenario, so that the batch
// renders them with its own machinery. Each scenario is read as the generator's config reader
// reads it (every field defaulted, the nested ones field by field) and drawn as its Sample
// Viewer page draws it: the image size, the camera at target + radius * (sin phi sin theta,
// cos phi, sin phi cos theta) with the vertical field of view, the environment alone (no key
// light), ACES (Hill's fit) after the Sample Viewer's exposure boost of 1 / 0.6, and a
// transparent clear unless the scenario draws the skybox.
#include "batch_json.h"

#include "util/error.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using json = nlohmann::json;
using bvi_batch::bad_job;
using bvi_batch::copy_string;
using bvi_batch::resolve;

// The generator's defaults (its config-reader.ts) for fields a scenario leaves out.
const char *const default_lighting = "../../../environments/lightroom_14b.hdr";

// The Sample Viewer's ACES_HILL_EXPOSURE_BOOST divides the colour by 0.6 before Hill's fit.
const double sample_viewer_exposure_ev = -std::log2(0.6);

// A camera radius of 0 (the camera at its target, as two scenarios have it) as a distance our
// orbit takes: 0 would mean "framed on the scene".
const float zero_radius = 1e-4f;

bool is_file(const std::string &path)
{
    struct stat info;
    return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

std::vector<std::string> split_path(const std::string &path)
{
    std::vector<std::string> parts;
    std::stringstream stream(path);
    for (std::string part; std::getline(stream, part, '/');) {
        if (!part.empty() && part != ".") {
            parts.push_back(part);
        }
    }
    return parts;
}

std::string join(const std::vector<std::string> &parts, size_t from)
{
    std::string out;
    for (size_t i = from; i < parts.size(); i++) {
        out += (out.empty() ? "" : "/") + parts[i];
    }
    return out;
}

// The path less its leading "..", and from after a "Models" folder where it has one (the
// generator's checkout of glTF-Sample-Assets): what a folder of models or environments holds.
std::string relative_part(const std::string &path)
{
    std::vector<std::string> parts = split_path(path);
    size_t from = 0;
    while (from < parts.size() && parts[from] == "..") {
        from++;
    }
    for (size_t i = from; i + 1 < parts.size(); i++) {
        if (parts[i] == "Models") {
            from = i + 1;
        }
    }
    return join(parts, from);
}

std::string stem(const std::string &file)
{
    size_t dot = file.find_last_of('.');
    return dot == std::string::npos || dot == 0 ? file : file.substr(0, dot);
}

// The model as written (MODEL/VARIANT/FILE under the folder), else the same model in another
// variant folder (a shared copy keeps only some: glTF, glTF-Binary, glTF-Embedded, glTF-Draco),
// else the file directly in the folder. "" when none is there; `tried` says where it looked.
std::string find_model(const std::string &folder, const std::string &written, std::string &tried)
{
    std::string relative = relative_part(written);
    std::vector<std::string> parts = split_path(relative);
    std::string file = parts.empty() ? written : parts.back();
    std::string model = parts.size() >= 3 ? parts[parts.size() - 3] : stem(file);
    std::vector<std::string> candidates = {resolve(folder, relative)};
    const char *const variants[][2] = {
        {"glTF", ".gltf"}, {"glTF-Binary", ".glb"}, {"glTF-Embedded", ".gltf"}, {"glTF-Draco", ".gltf"}};
    for (const auto &variant : variants) {
        candidates.push_back(folder + "/" + model + "/" + variant[0] + "/" + model + variant[1]);
    }
    candidates.push_back(folder + "/" + file);
    for (const std::string &candidate : candidates) {
        if (is_file(candidate)) {
            return candidate;
        }
    }
    tried = model + " (" + written + ")";
    return "";
}

// The environment as written under the folder, else its file name there.
std::string find_environment(const std::string &folder, const std::string &written)
{
    std::string relative = relative_part(written);
    std::vector<std::string> parts = split_path(relative);
    for (const std::string &candidate : {resolve(folder, relative),
                                         folder + "/" + (parts.empty() ? written : parts.back())}) {
        if (is_file(candidate)) {
            return candidate;
        }
    }
    return "";
}

// A scenario's field, with the generator's default where it has none (a copy: the default may
// be a temporary).
json field(const json &scenario, const char *key, const json &fallback)
{
    return scenario.contains(key) ? scenario[key] : fallback;
}

double member(const json &object, const char *parent, const char *key, double fallback)
{
    if (!object.is_object()) {
        throw bad_job(std::string("\"") + parent + "\" is not an object");
    }
    if (!object.contains(key)) {
        return fallback;
    }
    const json &value = object[key];
    if (!value.is_number() || !std::isfinite(value.get<double>())) {
        throw bad_job(std::string("\"") + parent + "." + key + "\": " + value.dump() + " is not a number");
    }
    return value.get<double>();
}

int dimension(const json &dimensions, const char *key)
{
    double value = member(dimensions, "dimensions", key, 768);
    if (!(value >= 1 && value <= 16384 && value == std::floor(value))) {
        throw bad_job(std::string("\"dimensions.") + key + "\" must be a whole number from 1 to 16384");
    }
    return int(value);
}

bv_camera scenario_camera(const json &scenario)
{
    json target = field(scenario, "target", json::object()), orbit = field(scenario, "orbit", json::object());
    bv_camera camera = {};
    camera.has_target = true;
    camera.target[0] = float(member(target, "target", "x", 0.0));
    camera.target[1] = float(member(target, "target", "y", 0.0));
    camera.target[2] = float(member(target, "target", "z", 0.0));
    double theta = member(orbit, "orbit", "theta", 0.0), phi = member(orbit, "orbit", "phi", 90.0);
    double radius = member(orbit, "orbit", "radius", 1.0);
    if (!(phi >= 0.0 && phi <= 180.0) || !(radius >= 0.0)) {
        throw bad_job("\"orbit\": phi must be from 0 to 180 degrees and the radius not negative");
    }
    camera.yaw_deg = float(theta);
    camera.pitch_deg = float(90.0 - phi);
    camera.distance = radius > 0.0 ? float(radius) : zero_radius;
    json fov = field(scenario, "verticalFoV", 45);
    if (!fov.is_number() || !(fov.get<double>() > 0.0 && fov.get<double>() < 180.0)) {
        throw bad_job("\"verticalFoV\": " + fov.dump() + " is not between 0 and 180 degrees");
    }
    camera.fov_deg = float(fov.get<double>());
    return camera;
}

std::string scenario_string(const json &scenario, const char *key, const json &fallback)
{
    json value = field(scenario, key, fallback);
    if (!value.is_string() || value.get<std::string>().empty()) {
        throw bad_job(std::string("\"") + key + "\": " + value.dump() + " is not a path");
    }
    return value.get<std::string>();
}

// The lighting of every scenario where the command names one, else the scenario's file under
// the environments folder ("" for none found).
void scenario_lighting(const bv_batch_desc &desc, const json &scenario, bvi_batch_job &job, std::string &missing)
{
    std::string written = scenario_string(scenario, "lighting", default_lighting);
    std::string chosen = desc.environment_override ? desc.environment_override : "";
    if (chosen == "none" || chosen == "neutral") {
        job.lighting = chosen == "none" ? BVI_LIGHTING_NONE : BVI_LIGHTING_NEUTRAL;
        return;
    }
    if (chosen.empty() && desc.environments_dir) {
        chosen = find_environment(desc.environments_dir, written);
    }
    if (chosen.empty()) {
        missing = "environment " + written + " not found under " +
                  (desc.environments_dir ? desc.environments_dir : "(no --environments folder)");
        return;
    }
    job.lighting = BVI_LIGHTING_FILE;
    job.environment = copy_string(chosen);
}

// The Sample Viewer page's view of a scenario: the environment alone, or the key light where
// there is none; the sky where the scenario draws it, else a transparent clear.
bv_view_desc scenario_view(const json &scenario, bvi_job_lighting lighting)
{
    bv_view_desc view = {};
    view.visible_texture_detail = true;
    view.camera = scenario_camera(scenario);
    view.tone_map = BV_TONE_MAP_ACES;
    view.exposure_ev = float(sample_viewer_exposure_ev);
    view.no_key_light = lighting != BVI_LIGHTING_NONE;
    json skybox = field(scenario, "renderSkybox", false);
    if (!skybox.is_boolean()) {
        throw bad_job("\"renderSkybox\": " + skybox.dump() + " is not true or false");
    }
    if (!skybox.get<bool>()) {
        view.transparent_background = true;
    } else if (lighting != BVI_LIGHTING_NONE) {
        view.sky = BV_SKY_ENVIRONMENT;
    }
    return view;
}

std::string reference_for(const bv_batch_desc &desc, const std::string &name)
{
    if (!desc.compare_with) {
        return "";
    }
    for (const std::string &candidate : {std::string(desc.compare_with) + "/" + name + ".png",
                                         std::string(desc.compare_with) + "/" + name + "/gltf-sample-viewer-golden.png"}) {
        if (is_file(candidate)) {
            return candidate;
        }
    }
    return "";
}

// One scenario: a job, or a skipped entry when its model or environment is not at hand
// (with desc.strict, a job that fails with the reason instead).
void translate(const bv_batch_desc &desc, const json &scenario, std::vector<bvi_batch_job> &jobs,
               std::vector<bvi_skipped_job> &skipped)
{
    if (!scenario.is_object()) {
        throw bad_job("a scenario must be an object");
    }
    json name_value = field(scenario, "name", nullptr);
    if (!name_value.is_string() || name_value.get<std::string>().empty() ||
        name_value.get<std::string>().find('/') != std::string::npos || name_value.get<std::string>()[0] == '.') {
        throw bad_job("\"name\": " + name_value.dump() + " is not a name for a file");
    }
    std::string name = name_value.get<std::string>();
    std::string written = scenario_string(scenario, "model", nullptr), tried, missing;
    std::string model = find_model(desc.models_dir ? desc.models_dir : ".", written, tried);
    if (model.empty()) {
        missing = "model " + tried + " not found under " + (desc.models_dir ? desc.models_dir : ".");
    }
    bvi_batch_job job = {};
    json dimensions = field(scenario, "dimensions", json::object());
    job.width = dimension(dimensions, "width");
    job.height = dimension(dimensions, "height");
    job.threshold_db = BV_COMPARE_DEFAULT_THRESHOLD_DB;
    try {
        if (missing.empty()) {
            scenario_lighting(desc, scenario, job, missing);
        }
        job.view = scenario_view(scenario, job.lighting);
        job.name = copy_string(name);
        std::string output = std::string(desc.output_dir ? desc.output_dir : ".") + "/" + name + ".png";
        job.output = copy_string(output);
        if (!missing.empty() && !desc.strict) {
            skipped.push_back(bvi_skipped_job{copy_string(name), copy_string(missing)});
            bvi_batch::free_job(job);
            return;
        }
        job.asset = copy_string(model.empty() ? written : model);
        job.error = missing.empty() ? nullptr : copy_string(missing);
        std::string reference = reference_for(desc, name);
        job.reference = reference.empty() ? nullptr : copy_string(reference);
    } catch (...) {
        bvi_batch::free_job(job);
        throw;
    }
    jobs.push_back(job);
}

std::string scenario_label(const json &scenario, size_t index)
{
    std::string label = "scenarios[" + std::to_string(index) + "]";
    if (scenario.is_object() && scenario.contains("name") && scenario["name"].is_string()) {
        label += " (" + scenario["name"].get<std::string>() + ")";
    }
    return label;
}

} // namespace

extern "C" bv_result bvi_glue_read_scenarios(const bv_batch_desc *desc, bvi_batch_file *out)
{
    *out = bvi_batch_file{};
    const char *path = desc->scenarios_path;
    std::vector<bvi_batch_job> jobs;
    std::vector<bvi_skipped_job> skipped;
    auto discard = [&]() {
        bvi_batch::free_jobs(jobs);
        for (bvi_skipped_job &entry : skipped) {
            std::free(entry.name);
            std::free(entry.reason);
        }
    };
    try {
        std::ifstream file(path, std::ios::binary);
        if (!file) {
            return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read the scenarios file", path);
        }
        std::stringstream text;
        text << file.rdbuf();
        json root = json::parse(text.str());
        if (!root.is_object() || !root.contains("scenarios") || !root["scenarios"].is_array()) {
            return bvi_fail(BV_ERROR_INVALID_FILE, "%s: expected an object with a \"scenarios\" list", path);
        }
        size_t index = 0;
        for (const json &scenario : root["scenarios"]) {
            try {
                translate(*desc, scenario, jobs, skipped);
            } catch (const bad_job &problem) {
                discard();
                return bvi_fail(BV_ERROR_INVALID_FILE, "%s: %s: %s", path,
                                scenario_label(scenario, index).c_str(), problem.what());
            }
            index++;
        }
        return bvi_batch::hand_over(jobs, skipped, path, out);
    } catch (const json::exception &error) {
        discard();
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: %s", path, error.what());
    } catch (const std::exception &error) {
        discard();
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: %s", path, error.what());
    }
}
