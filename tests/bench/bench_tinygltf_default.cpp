// The baseline of tests/bench/load_bench.sh: tinygltf's own default loading of a file, as
// Debian's shared libtinygltf does it: JSON, buffers and every image decoded by its built-in
// stb_image, one after another. Only the declarations of tiny_gltf.h are used (no
// TINYGLTF_IMPLEMENTATION): the code measured is the packaged library's, not a build of ours.
// Debian builds it without Draco and then refuses a file whose accessors only Draco fills
// ("accessor[0] invalid bufferView"); for such a file --images times what tinygltf's default
// would spend on its images: reading each file and decoding it with tinygltf::LoadImageData,
// the library's stb_image callback, one after another as tinygltf does.
//
// usage: bench_tinygltf_default FILE [RUNS]
//        bench_tinygltf_default --images RUNS IMAGE...
// Prints the milliseconds of each run, one a line, after one unmeasured warm-up run; what was
// loaded goes to stderr.
#include <tiny_gltf.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace {

bool ends_with(const std::string &text, const std::string &suffix)
{
    return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// One load; the model is destroyed after the clock stops, as load_bench times only the load.
bool load_once(const std::string &path, tinygltf::Model &model, double &ms)
{
    tinygltf::TinyGLTF loader;
    std::string error, warning;
    auto started = std::chrono::steady_clock::now();
    bool ok = ends_with(path, ".glb") ? loader.LoadBinaryFromFile(&model, &error, &warning, path)
                                      : loader.LoadASCIIFromFile(&model, &error, &warning, path);
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    if (!ok) {
        std::fprintf(stderr, "bench_tinygltf_default: %s: %s\n", path.c_str(), error.c_str());
    }
    return ok;
}

// Reads and decodes each image as tinygltf's default loader does for an external image URI.
bool decode_images_once(char **paths, int count, double &ms, size_t &pixel_bytes)
{
    pixel_bytes = 0;
    auto started = std::chrono::steady_clock::now();
    for (int i = 0; i < count; i++) {
        std::ifstream file(paths[i], std::ios::binary);
        std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        tinygltf::Image image;
        std::string error, warning;
        if (bytes.empty() || !tinygltf::LoadImageData(&image, i, &error, &warning, 0, 0, bytes.data(),
                                                      int(bytes.size()), nullptr)) {
            std::fprintf(stderr, "bench_tinygltf_default: %s: cannot decode: %s\n", paths[i], error.c_str());
            return false;
        }
        pixel_bytes += image.image.size();
    }
    ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
    return true;
}

int images_only(int runs, char **paths, int count)
{
    for (int run = -1; run < runs; run++) {
        double ms = 0.0;
        size_t pixel_bytes = 0;
        if (!decode_images_once(paths, count, ms, pixel_bytes)) {
            return 1;
        }
        if (run < 0) {
            std::fprintf(stderr, "tinygltf LoadImageData: %d images decoded (%zu pixel bytes)\n", count,
                         pixel_bytes);
        } else {
            std::printf("%.3f\n", ms);
        }
    }
    return 0;
}

void describe(const tinygltf::Model &model)
{
    size_t decoded = 0, pixel_bytes = 0;
    for (const tinygltf::Image &image : model.images) {
        decoded += image.image.empty() ? 0 : 1;
        pixel_bytes += image.image.size();
    }
    std::fprintf(stderr, "tinygltf default: %zu meshes, %zu of %zu images decoded (%zu pixel bytes)\n",
                 model.meshes.size(), decoded, model.images.size(), pixel_bytes);
}

} // namespace

int main(int argc, char **argv)
{
    if (argc >= 4 && std::string(argv[1]) == "--images") {
        int runs = std::atoi(argv[2]);
        return runs < 1 ? 2 : images_only(runs, argv + 3, argc - 3);
    }
    if (argc < 2 || argc > 3) {
        std::fprintf(stderr, "usage: bench_tinygltf_default FILE [RUNS]\n"
                             "       bench_tinygltf_default --images RUNS IMAGE...\n");
        return 2;
    }
    std::string path = argv[1];
    int runs = argc == 3 ? std::atoi(argv[2]) : 9;
    if (runs < 1) {
        std::fprintf(stderr, "bench_tinygltf_default: RUNS must be at least 1\n");
        return 2;
    }
    for (int run = -1; run < runs; run++) { // run -1 warms the file cache and the allocator
        tinygltf::Model model;
        double ms = 0.0;
        if (!load_once(path, model, ms)) {
            return 1;
        }
        if (run < 0) {
            describe(model);
        } else {
            std::printf("%.3f\n", ms);
        }
    }
    return 0;
}
