// Reading a batch file (bumpview batch JOBS.json) into plain C jobs. Each entry of "jobs" may
// give a list for shading, normal_format, view and size; the entry expands into every
// combination (asset x view x normal format x shading x size), each a job of its own.
#include "batch_json.h"
#include "c_array.h"

#include "util/error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using json = nlohmann::json;

using bvi_batch::bad_job;
using bvi_batch::copy_string;
using bvi_batch::folder_of;
using bvi_batch::resolve;

// A job's field: the entry's, else the defaults', else none.
const json *lookup(const json &entry, const json &defaults, const char *key)
{
    return entry.contains(key) ? &entry[key] : defaults.contains(key) ? &defaults[key] : nullptr;
}

// A value given as one item or a list of them, from the entry or else the defaults.
std::vector<json> choices(const json &entry, const json &defaults, const char *key, const json &fallback)
{
    const json *value = lookup(entry, defaults, key);
    if (!value) {
        return {fallback};
    }
    if (value->is_array()) {
        if (value->empty()) {
            throw bad_job(std::string("\"") + key + "\" is an empty list");
        }
        return std::vector<json>(value->begin(), value->end());
    }
    return {*value};
}

template <typename T>
T named(const json &value, const char *key, const char *(*name_of)(T), int count)
{
    if (value.is_string()) {
        for (int i = 0; i < count; i++) {
            const char *name = name_of(static_cast<T>(i));
            if (name && value.get<std::string>() == name) {
                return static_cast<T>(i);
            }
        }
    }
    throw bad_job(std::string("\"") + key + "\": " + value.dump() + " is not a known name");
}

void parse_size(const json &value, int &width, int &height)
{
    int used = 0;
    std::string text = value.is_string() ? value.get<std::string>() : "";
    if (std::sscanf(text.c_str(), "%dx%d%n", &width, &height, &used) != 2 || used != int(text.size()) ||
        width < 1 || height < 1 || width > 16384 || height > 16384) {
        throw bad_job("\"size\": " + value.dump() + " is not WIDTHxHEIGHT (1 to 16384)");
    }
}

double number(const json &entry, const json &defaults, const char *key, double fallback)
{
    const json *value = lookup(entry, defaults, key);
    if (!value) {
        return fallback;
    }
    if (!value->is_number()) {
        throw bad_job(std::string("\"") + key + "\": " + value->dump() + " is not a number");
    }
    return value->get<double>();
}

std::string text(const json &entry, const json &defaults, const char *key, const std::string &fallback)
{
    const json *value = lookup(entry, defaults, key);
    if (!value) {
        return fallback;
    }
    if (!value->is_string()) {
        throw bad_job(std::string("\"") + key + "\": " + value->dump() + " is not a string");
    }
    return value->get<std::string>();
}

// "key": [a, b, c], from the entry or else the defaults; false when neither has it.
bool three_numbers(const json &entry, const json &defaults, const char *key, double out[3])
{
    const json *value = lookup(entry, defaults, key);
    if (!value) {
        return false;
    }
    if (!value->is_array() || value->size() != 3 || !(*value)[0].is_number() ||
        !(*value)[1].is_number() || !(*value)[2].is_number()) {
        throw bad_job(std::string("\"") + key + "\": " + value->dump() + " is not [number, number, number]");
    }
    for (int i = 0; i < 3; i++) {
        out[i] = (*value)[i].get<double>();
        if (!std::isfinite(out[i])) {
            throw bad_job(std::string("\"") + key + "\": " + value->dump() + " is not finite");
        }
    }
    return true;
}

// "background": [r, g, b] (sRGB, 0 to 1), "transparent" (RGBA, alpha the scene's coverage), or
// the environment drawn behind the scene: "environment" (sharp) or "blurred".
void parse_background(const json &entry, const json &defaults, bv_view_desc &view)
{
    const json *value = lookup(entry, defaults, "background");
    double rgb[3];
    if (value && value->is_string()) {
        std::string name = value->get<std::string>();
        if (name == "transparent") {
            view.transparent_background = true;
        } else if (!bv_sky_from_name(name.c_str(), &view.sky) || view.sky == BV_SKY_NONE) {
            throw bad_job("\"background\": " + value->dump() +
                          " is not [r, g, b], \"transparent\", \"environment\" or \"blurred\"");
        }
    } else if (three_numbers(entry, defaults, "background", rgb)) {
        for (int i = 0; i < 3; i++) {
            if (!(rgb[i] >= 0.0 && rgb[i] <= 1.0)) {
                throw bad_job("\"background\": " + value->dump() + " has a channel outside 0 to 1");
            }
            view.background[i] = float(rgb[i]);
        }
        view.custom_background = true;
    }
}

// The orbit camera: "yaw", "pitch" (degrees) and "distance", or model-viewer's "orbit": [theta, phi,
// radius] (the camera at target + radius * (sin phi sin theta, cos phi, sin phi cos theta)),
// "target": [x, y, z] and "fov" (vertical, degrees).
bv_camera parse_camera(const json &entry, const json &defaults)
{
    bv_camera camera = {};
    camera.yaw_deg = float(number(entry, defaults, "yaw", 0.0));
    camera.pitch_deg = float(number(entry, defaults, "pitch", 0.0));
    double distance = number(entry, defaults, "distance", 0.0);
    if (!(distance >= 0.0) || !std::isfinite(distance)) {
        throw bad_job("\"distance\" must be positive (0: framed on the scene)");
    }
    camera.distance = float(distance);
    double orbit[3], target[3];
    if (three_numbers(entry, defaults, "orbit", orbit)) {
        if (!(orbit[1] >= 0.0 && orbit[1] <= 180.0) || !(orbit[2] > 0.0)) {
            throw bad_job("\"orbit\": phi must be from 0 to 180 degrees and the radius positive");
        }
        camera.yaw_deg = float(orbit[0]);
        camera.pitch_deg = float(90.0 - orbit[1]);
        camera.distance = float(orbit[2]);
    }
    if (three_numbers(entry, defaults, "target", target)) {
        camera.has_target = true;
        for (int i = 0; i < 3; i++) {
            camera.target[i] = float(target[i]);
        }
    }
    double fov = number(entry, defaults, "fov", 0.0);
    if (!(fov >= 0.0 && fov < 180.0)) {
        throw bad_job("\"fov\" must be between 0 and 180 degrees (0: the default, 45)");
    }
    camera.fov_deg = float(fov);
    return camera;
}

// "light": "none" (no key light) or [azimuth, elevation] in degrees, as shot's --light AZ,EL:
// azimuth about +Y from +Z toward +X, elevation above the horizon.
void parse_light(const json &entry, const json &defaults, bv_view_desc &view)
{
    const json *value = lookup(entry, defaults, "light");
    if (!value) {
        return;
    }
    if (value->is_string() && value->get<std::string>() == "none") {
        view.no_key_light = true;
        return;
    }
    bool pair = value->is_array() && value->size() == 2 && (*value)[0].is_number() && (*value)[1].is_number();
    double azimuth = pair ? (*value)[0].get<double>() : 0.0, elevation = pair ? (*value)[1].get<double>() : 0.0;
    if (!pair || !std::isfinite(azimuth) || !(elevation >= -90.0 && elevation <= 90.0)) {
        throw bad_job("\"light\": " + value->dump() +
                      " is not \"none\" or [azimuth, elevation] in degrees (elevation from -90 to 90)");
    }
    const double to_radians = 3.14159265358979323846 / 180.0;
    double az = azimuth * to_radians, el = elevation * to_radians;
    view.light_direction[0] = float(std::cos(el) * std::sin(az));
    view.light_direction[1] = float(std::sin(el));
    view.light_direction[2] = float(std::cos(el) * std::cos(az));
}

// The job's lighting as it was written: "environment": "neutral" (the default), "none" or a file
// (relative to the jobs file); the path for a file, else "".
struct lighting_spec {
    bvi_job_lighting kind = BVI_LIGHTING_NEUTRAL;
    std::string path;
};

lighting_spec parse_lighting(const json &entry, const json &defaults, const std::string &folder, bv_view_desc &view)
{
    lighting_spec spec;
    if (const json *value = lookup(entry, defaults, "environment")) {
        if (!value->is_string() || value->get<std::string>().empty()) {
            throw bad_job("\"environment\": " + value->dump() + " is not \"neutral\", \"none\" or a file");
        }
        std::string name = value->get<std::string>();
        spec.kind = name == "neutral" ? BVI_LIGHTING_NEUTRAL : name == "none" ? BVI_LIGHTING_NONE : BVI_LIGHTING_FILE;
        spec.path = spec.kind == BVI_LIGHTING_FILE ? resolve(folder, name) : "";
    }
    double intensity = number(entry, defaults, "environment_intensity", 1.0);
    if (!(intensity > 0.0 && intensity <= 1e6)) {
        throw bad_job("\"environment_intensity\" must be a positive number");
    }
    double rotation = number(entry, defaults, "environment_rotation", 0.0);
    if (!std::isfinite(rotation)) {
        throw bad_job("\"environment_rotation\" must be a number of degrees");
    }
    view.environment_intensity = float(intensity);
    view.environment_rotation_deg = float(rotation);
    if (spec.kind == BVI_LIGHTING_NONE && view.sky != BV_SKY_NONE) {
        throw bad_job(std::string("\"background\": \"") + bv_sky_name(view.sky) +
                      "\" needs an environment, and \"environment\" is \"none\"");
    }
    return spec;
}

// {name}, {shading}, {format}, {view}, {size} in output and reference patterns.
std::string expand(std::string pattern, const std::vector<std::pair<std::string, std::string>> &fields)
{
    for (const auto &field : fields) {
        std::string key = "{" + field.first + "}";
        for (size_t at; (at = pattern.find(key)) != std::string::npos;) {
            pattern.replace(at, key.size(), field.second);
        }
    }
    return pattern;
}

std::string base_name(const std::string &asset)
{
    size_t slash = asset.find_last_of('/');
    std::string name = slash == std::string::npos ? asset : asset.substr(slash + 1);
    size_t dot = name.find_last_of('.');
    return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

// "variant" (KHR_materials_variants): a name or an index; "" when not given.
std::string variant_of(const json &entry, const json &defaults)
{
    const json *variant = lookup(entry, defaults, "variant");
    if (!variant) {
        return "";
    }
    if (!variant->is_string() && !variant->is_number_unsigned()) {
        throw bad_job("\"variant\" must be a variant's name or index");
    }
    return variant->is_string() ? variant->get<std::string>() : std::to_string(variant->get<uint64_t>());
}

// "time" (seconds, one or a list) and "animation" (all, an index or a name): each job of the
// entry posed at each time, "{time}" in its output (else "-tT" before the extension) and its name
// telling them apart. `first` is the entry's first job.
void expand_times(const json &entry, const json &defaults, size_t first, std::vector<bvi_batch_job> &jobs)
{
    const json *animation = lookup(entry, defaults, "animation");
    if (!lookup(entry, defaults, "time") && !animation) {
        return;
    }
    if (animation && !animation->is_string() && !animation->is_number_unsigned()) {
        throw bad_job("\"animation\" must be \"all\", an index or a name");
    }
    std::string chosen = !animation ? "all" : animation->is_string() ? animation->get<std::string>()
                                                                    : std::to_string(animation->get<uint64_t>());
    std::vector<bvi_batch_job> untimed(jobs.begin() + long(first), jobs.end());
    jobs.resize(first);
    for (const json &time : choices(entry, defaults, "time", 0.0)) {
        if (!time.is_number() || !std::isfinite(time.get<double>())) {
            throw bad_job("\"time\" must be seconds, or a list of them");
        }
        char text_time[32];
        std::snprintf(text_time, sizeof text_time, "%g", time.get<double>());
        for (const bvi_batch_job &base : untimed) {
            std::string output = base.output, name = std::string(base.name) + "-t" + text_time;
            size_t at = output.find("{time}");
            if (at != std::string::npos) {
                output.replace(at, 6, text_time);
            } else {
                size_t dot = output.find_last_of('.'), slash = output.find_last_of('/');
                at = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? output.size() : dot;
                output.insert(at, std::string("-t") + text_time);
            }
            bvi_batch_job job = base;
            job.name = copy_string(name);
            job.output = copy_string(output);
            job.asset = base.asset ? copy_string(base.asset) : nullptr;
            job.reference = base.reference ? copy_string(base.reference) : nullptr;
            job.environment = base.environment ? copy_string(base.environment) : nullptr;
            job.variant = base.variant ? copy_string(base.variant) : nullptr;
            job.error = nullptr;
            job.timed = true;
            job.time = float(time.get<double>());
            job.animation = copy_string(chosen);
            jobs.push_back(job);
        }
    }
    bvi_batch::free_jobs(untimed);
}

void expand_entry(const json &entry, const json &defaults, const std::string &folder,
                  const std::string &output_dir, std::vector<bvi_batch_job> &jobs)
{
    if (!entry.is_object()) {
        throw bad_job("a job must be an object");
    }
    std::string asset = text(entry, json::object(), "asset", "");
    std::string name = text(entry, json::object(), "name", asset.empty() ? "sample" : base_name(asset));
    std::string output = text(entry, defaults, "output", "{name}-{shading}-{format}-{view}-{size}.png");
    std::string reference = text(entry, defaults, "reference", "");
    double threshold = number(entry, defaults, "threshold", BV_COMPARE_DEFAULT_THRESHOLD_DB);
    if (!(threshold > 0.0)) {
        throw bad_job("\"threshold\" must be positive (decibels)");
    }
    double samples = number(entry, defaults, "samples", 0.0);
    if (!(samples >= 0.0 && samples <= 64.0 && samples == double(int(samples)))) {
        throw bad_job("\"samples\" must be a whole number from 1 to 64 (0: the default, 4)");
    }
    std::string variant = variant_of(entry, defaults);
    bv_view_desc base = {};
    base.visible_texture_detail = true; // each job is one view at one size
    base.camera = parse_camera(entry, defaults);
    if (const json *tone_map = lookup(entry, defaults, "tonemap")) {
        base.tone_map = named<bv_tone_map>(*tone_map, "tonemap", bv_tone_map_name, BV_TONE_MAP_COUNT);
    }
    parse_background(entry, defaults, base);
    double exposure = number(entry, defaults, "exposure", 0.0);
    if (!(std::fabs(exposure) <= 64.0)) {
        throw bad_job("\"exposure\" must be a number of stops from -64 to 64");
    }
    base.exposure_ev = float(exposure);
    parse_light(entry, defaults, base);
    lighting_spec lighting = parse_lighting(entry, defaults, folder, base);
    for (const json &shading : choices(entry, defaults, "shading", "pbr")) {
        for (const json &format : choices(entry, defaults, "normal_format", "rgb8")) {
            for (const json &view : choices(entry, defaults, "view", "lit")) {
                for (const json &size : choices(entry, defaults, "size", "640x480")) {
                    bvi_batch_job job = {};
                    job.view = base;
                    job.view.shading = named<bv_shading>(shading, "shading", bv_shading_name, BV_SHADING_COUNT);
                    job.view.normal_format = named<bv_normal_format>(format, "normal_format",
                                                                     bv_normal_format_name, BV_NORMAL_FORMAT_COUNT);
                    job.view.view = named<bv_debug_view>(view, "view", bv_debug_view_name, BV_VIEW_COUNT);
                    parse_size(size, job.width, job.height);
                    std::vector<std::pair<std::string, std::string>> fields = {
                        {"name", name}, {"shading", shading.get<std::string>()},
                        {"format", format.get<std::string>()}, {"view", view.get<std::string>()},
                        {"size", size.get<std::string>()}};
                    std::string job_name = expand("{name}-{shading}-{format}-{view}-{size}", fields);
                    job.name = copy_string(job_name);
                    job.asset = asset.empty() ? nullptr : copy_string(resolve(folder, asset));
                    job.output = copy_string(resolve(output_dir, expand(output, fields)));
                    job.reference = reference.empty() ? nullptr : copy_string(resolve(folder, expand(reference, fields)));
                    job.threshold_db = threshold;
                    job.samples = int(samples);
                    job.lighting = lighting.kind;
                    job.environment = lighting.path.empty() ? nullptr : copy_string(lighting.path);
                    job.variant = variant.empty() ? nullptr : copy_string(variant);
                    jobs.push_back(job);
                }
            }
        }
    }
}

} // namespace

using bvi_batch::free_jobs;

extern "C" bv_result bvi_glue_read_batch(const char *path, const char *output_dir_override,
                                        bvi_batch_file *out)
{
    *out = bvi_batch_file{};
    std::vector<bvi_batch_job> jobs;
    try {
        std::ifstream file(path, std::ios::binary);
        if (!file) {
            return bvi_fail(BV_ERROR_INVALID_FILE, "%s: cannot read the jobs file", path);
        }
        std::stringstream text;
        text << file.rdbuf();
        json root = json::parse(text.str());
        if (!root.is_object() || !root.contains("jobs") || !root["jobs"].is_array()) {
            return bvi_fail(BV_ERROR_INVALID_FILE, "%s: expected an object with a \"jobs\" list", path);
        }
        json defaults = root.value("defaults", json::object());
        std::string folder = folder_of(path);
        std::string output_dir = output_dir_override ? std::string(output_dir_override)
                                                     : resolve(folder, root.value("output_dir", std::string(".")));
        size_t index = 0;
        for (const json &entry : root["jobs"]) {
            try {
                size_t first = jobs.size();
                expand_entry(entry, defaults, folder, output_dir, jobs);
                expand_times(entry, defaults, first, jobs);
            } catch (const bad_job &problem) {
                free_jobs(jobs);
                return bvi_fail(BV_ERROR_INVALID_FILE, "%s: jobs[%zu]: %s", path, index, problem.what());
            }
            index++;
        }
        std::vector<bvi_skipped_job> none;
        return bvi_batch::hand_over(jobs, none, path, out);
    } catch (const json::exception &error) {
        free_jobs(jobs);
        return bvi_fail(BV_ERROR_INVALID_FILE, "%s: %s", path, error.what());
    } catch (const std::exception &error) {
        free_jobs(jobs);
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: %s", path, error.what());
    }
}

bv_result bvi_batch::hand_over(std::vector<bvi_batch_job> &jobs, std::vector<bvi_skipped_job> &skipped,
                               const char *path, bvi_batch_file *out)
{
    out->jobs = bvi_copy_to_c(jobs);
    out->skipped = bvi_copy_to_c(skipped);
    if ((!jobs.empty() && !out->jobs) || (!skipped.empty() && !out->skipped)) {
        std::free(out->jobs);
        std::free(out->skipped);
        *out = bvi_batch_file{};
        free_jobs(jobs);
        for (bvi_skipped_job &entry : skipped) {
            std::free(entry.name);
            std::free(entry.reason);
        }
        return bvi_fail(BV_ERROR_OUT_OF_MEMORY, "%s: out of memory", path);
    }
    out->job_count = uint32_t(jobs.size());
    out->skipped_count = uint32_t(skipped.size());
    jobs.clear();
    skipped.clear();
    return BV_SUCCESS;
}

extern "C" void bvi_batch_file_free(bvi_batch_file *file)
{
    for (uint32_t i = 0; i < file->job_count; i++) {
        bvi_batch::free_job(file->jobs[i]);
    }
    for (uint32_t i = 0; i < file->skipped_count; i++) {
        std::free(file->skipped[i].name);
        std::free(file->skipped[i].reason);
    }
    std::free(file->jobs);
    std::free(file->skipped);
    *file = bvi_batch_file{};
}
