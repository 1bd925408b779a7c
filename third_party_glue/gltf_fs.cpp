#include "gltf_fs.h"

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sys/stat.h>

namespace {

bool resolve(const std::string &path, std::string &real)
{
    char buffer[PATH_MAX];
    if (!realpath(path.c_str(), buffer)) {
        return false;
    }
    real = buffer;
    return true;
}

bool is_inside(const std::string &root, const std::string &real)
{
    return real.size() > root.size() && real.compare(0, root.size(), root) == 0 &&
           real[root.size()] == '/';
}

bool file_exists(const std::string &path, void *)
{
    struct stat info;
    return stat(path.c_str(), &info) == 0 && S_ISREG(info.st_mode);
}

// No "~" or variable expansion: a URI names a file relative to the asset, nothing else.
std::string expand_nothing(const std::string &path, void *) { return path; }

bool read_whole_file(std::vector<unsigned char> *out, std::string *error, const std::string &path,
                     void *user_data)
{
    std::string message;
    if (!bvi_sandbox_read(*static_cast<bvi_sandbox *>(user_data), path, *out, message)) {
        if (error) {
            *error += message;
        }
        return false;
    }
    return true;
}

bool refuse_write(std::string *error, const std::string &path, const std::vector<unsigned char> &,
                  void *)
{
    if (error) {
        *error += path + ": loading never writes files";
    }
    return false;
}

} // namespace

bool bvi_sandbox_read(const bvi_sandbox &sandbox, const std::string &path,
                      std::vector<unsigned char> &out, std::string &error)
{
    std::string real;
    if (!resolve(path, real)) {
        error = path + ": " + std::strerror(errno);
        return false;
    }
    if (!sandbox.allow_outside && !is_inside(sandbox.root, real)) {
        error = path + ": resolves to " + real + ", outside the asset's folder " + sandbox.root +
                " (--allow-outside-uris permits it)";
        return false;
    }
    struct stat info;
    if (stat(real.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
        error = path + ": not a regular file";
        return false;
    }
    if (uint64_t(info.st_size) > sandbox.max_bytes) {
        error = path + ": " + std::to_string(info.st_size) + " bytes, over the limit of " +
                std::to_string(sandbox.max_bytes) + " (--max-buffer-size raises it)";
        return false;
    }
    FILE *file = std::fopen(real.c_str(), "rb");
    if (!file) {
        error = path + ": " + std::strerror(errno);
        return false;
    }
    out.resize(size_t(info.st_size));
    size_t got = out.empty() ? 0 : std::fread(out.data(), 1, out.size(), file);
    std::fclose(file);
    if (got != out.size()) {
        error = path + ": short read";
        return false;
    }
    return true;
}

tinygltf::FsCallbacks bvi_sandbox_callbacks(bvi_sandbox *sandbox)
{
    return tinygltf::FsCallbacks{file_exists, expand_nothing, read_whole_file, refuse_write, sandbox};
}
