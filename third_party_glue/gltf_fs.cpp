#include "gltf_fs.h"

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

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
    if (root == "/") { // the one realpath that ends in '/'
        return real.size() > 1;
    }
    return real.size() > root.size() && real.compare(0, root.size(), root) == 0 &&
           real[root.size()] == '/';
}

// Resolves a path under the sandbox's rules to a regular file it may read; on failure `problem`
// says why, without the path.
bool admit(const bvi_sandbox &sandbox, const std::string &path, std::string &real,
           struct stat &info, std::string &problem)
{
    if (!resolve(path, real)) {
        problem = errno == ENOENT ? "does not exist" : std::strerror(errno);
        return false;
    }
    if (!sandbox.allow_outside && !is_inside(sandbox.root, real)) {
        problem = "resolves to " + real + ", outside the asset's folder " + sandbox.root +
                  " (--allow-outside-uris permits it)";
        return false;
    }
    if (stat(real.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) {
        problem = "not a regular file";
        return false;
    }
    return true;
}

// admit(), and the file within the size cap.
bool admit_capped(const bvi_sandbox &sandbox, const std::string &path, std::string &real,
                  struct stat &info, std::string &problem)
{
    if (!admit(sandbox, path, real, info, problem)) {
        return false;
    }
    if (uint64_t(info.st_size) > sandbox.max_bytes) {
        problem = std::to_string(info.st_size) + " bytes, over the limit of " +
                  std::to_string(sandbox.max_bytes) + " (--max-buffer-size raises it)";
        return false;
    }
    return true;
}

// Reads a whole file under the sandbox's rules; on failure `problem` says why, without the path.
bool read_checked(const bvi_sandbox &sandbox, const std::string &path,
                  std::vector<unsigned char> &out, std::string &problem)
{
    std::string real;
    struct stat info;
    if (!admit_capped(sandbox, path, real, info, problem)) {
        return false;
    }
    FILE *file = std::fopen(real.c_str(), "rb");
    if (!file) {
        problem = std::strerror(errno);
        return false;
    }
    out.resize(size_t(info.st_size));
    size_t got = out.empty() ? 0 : std::fread(out.data(), 1, out.size(), file);
    std::fclose(file);
    if (got != out.size()) {
        problem = "short read";
        return false;
    }
    return true;
}

// Reads `parts` of the file at `real`, opened once; its size is checked again on the open file,
// which may have changed since it was admitted.
bool read_parts(const std::string &real, uint64_t whole_size, const std::vector<bvi_file_part> &parts,
                std::vector<unsigned char> &out, std::string &problem)
{
    int fd = open(real.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
        problem = std::strerror(errno);
        return false;
    }
    struct stat info;
    bool ok = fstat(fd, &info) == 0 && uint64_t(info.st_size) == whole_size;
    if (!ok) {
        problem = "changed size while being read";
    }
    for (size_t i = 0; ok && i < parts.size(); i++) {
        const bvi_file_part &part = parts[i];
        ok = part.offset <= whole_size && part.length <= whole_size - part.offset &&
             part.to <= out.size() && part.length <= out.size() - part.to;
        for (uint64_t done = 0; ok && done < part.length;) {
            ssize_t got = pread(fd, out.data() + part.to + done, size_t(part.length - done),
                                off_t(part.offset + done));
            if (got < 0 && errno == EINTR) {
                continue;
            }
            if (got <= 0) {
                problem = got < 0 ? std::strerror(errno) : "short read";
                ok = false;
            } else {
                done += uint64_t(got);
            }
        }
    }
    close(fd);
    return ok;
}

// Every candidate that expand_uri_path kept "exists": the read then says precisely why a file
// cannot be had (missing, a directory, outside the folder, too large) instead of tinygltf's bare
// "File not found".
bool file_exists(const std::string &path, void *) { return !path.empty(); }

// No "~" or variable expansion: a URI names a file relative to the asset, nothing else.
// tinygltf joins the URI to the asset's folder (always absolute, a realpath), then to "." (the
// working directory, which a URI has no business reaching: dropped here). A URI that is itself
// an absolute path arrives as "<folder>//etc/passwd" and is taken as the path it names, for the
// sandbox to judge.
std::string expand_in(const bvi_sandbox &sandbox, const std::string &path)
{
    const std::string &root = sandbox.root;
    std::string prefix = root.back() == '/' ? root : root + "/";
    if (path.compare(0, prefix.size(), prefix) != 0) {
        return std::string();
    }
    if (path.size() > prefix.size() && path[prefix.size()] == '/') {
        return path.substr(prefix.size());
    }
    return path;
}

std::string expand_uri_path(const std::string &path, void *user_data)
{
    return expand_in(*static_cast<const bvi_sandbox *>(user_data), path);
}

bool read_whole_file(std::vector<unsigned char> *out, std::string *error, const std::string &path,
                     void *user_data)
{
    std::string problem;
    if (!read_checked(*static_cast<bvi_sandbox *>(user_data), path, *out, problem)) {
        if (error) {
            *error += problem; // tinygltf names the path itself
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
    std::string problem;
    if (!read_checked(sandbox, path, out, problem)) {
        error = path + ": " + problem;
        return false;
    }
    return true;
}

std::string bvi_sandbox_buffer_path(const bvi_sandbox &sandbox, const std::string &uri)
{
    // tinygltf's dlib::urldecode: '+' is a space, "%XY" a byte (a non-hex digit counts as 0).
    auto hex = [](char c) {
        return c >= '0' && c <= '9'   ? c - '0'
               : c >= 'a' && c <= 'f' ? c - 'a' + 10
               : c >= 'A' && c <= 'F' ? c - 'A' + 10
                                      : 0;
    };
    std::string decoded;
    for (size_t i = 0; i < uri.size(); i++) {
        if (uri[i] == '+') {
            decoded += ' ';
        } else if (uri[i] == '%' && uri.size() > i + 2) {
            decoded += char(hex(uri[i + 1]) << 4 | hex(uri[i + 2]));
            i += 2;
        } else {
            decoded += uri[i];
        }
    }
    // tinygltf's JoinPath, then our expand_uri_path.
    const std::string &root = sandbox.root;
    return expand_in(sandbox, root.back() == '/' ? root + decoded : root + "/" + decoded);
}

bool bvi_sandbox_read_parts(const bvi_sandbox &sandbox, const std::string &path, uint64_t whole_size,
                            const std::vector<bvi_file_part> &parts, std::vector<unsigned char> &out,
                            std::string &error)
{
    std::string real, problem;
    struct stat info;
    bool ok = admit_capped(sandbox, path, real, info, problem);
    if (ok && uint64_t(info.st_size) != whole_size) {
        problem = std::to_string(info.st_size) + " bytes, not " + std::to_string(whole_size);
        ok = false;
    }
    if (ok && !read_parts(real, whole_size, parts, out, problem)) {
        ok = false;
    }
    if (!ok) {
        error = path + ": " + problem;
    }
    return ok;
}

bool bvi_sandbox_read_head(const bvi_sandbox &sandbox, const std::string &path, size_t length,
                           std::vector<unsigned char> &out, uint64_t &file_size, std::string &error)
{
    std::string real, problem;
    struct stat info;
    bool ok = admit_capped(sandbox, path, real, info, problem);
    if (ok) {
        file_size = uint64_t(info.st_size);
        out.assign(size_t(std::min<uint64_t>(length, file_size)), 0);
        ok = read_parts(real, file_size, {{0, out.size(), 0}}, out, problem);
    }
    if (!ok) {
        error = path + ": " + problem;
    }
    return ok;
}

uint64_t bvi_sandbox_file_size(const bvi_sandbox &sandbox, const std::string &path)
{
    std::string real, problem;
    struct stat info;
    return admit(sandbox, path, real, info, problem) ? uint64_t(info.st_size) : 0;
}

tinygltf::FsCallbacks bvi_sandbox_callbacks(bvi_sandbox *sandbox)
{
    return tinygltf::FsCallbacks{file_exists, expand_uri_path, read_whole_file, refuse_write, sandbox};
}
