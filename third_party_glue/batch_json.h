// What the two readers of batch jobs share (batch_jobs.cpp: a jobs file, scenario_jobs.cpp: a
// Render Fidelity config): the error they throw for one bad entry, C strings the C side frees,
// and paths resolved against a folder.
#ifndef BV_BATCH_JSON_H
#define BV_BATCH_JSON_H

#include "glue.h"

#include <cstdlib>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace bvi_batch {

struct bad_job : std::exception {
    std::string message;
    explicit bad_job(std::string text) : message(std::move(text)) {}
    const char *what() const noexcept override { return message.c_str(); }
};

inline char *copy_string(const std::string &text)
{
    char *out = static_cast<char *>(std::malloc(text.size() + 1));
    if (!out) {
        throw std::bad_alloc();
    }
    std::memcpy(out, text.c_str(), text.size() + 1);
    return out;
}

inline std::string folder_of(const std::string &path)
{
    size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

inline std::string resolve(const std::string &folder, const std::string &path)
{
    return (!path.empty() && path[0] == '/') ? path : folder + "/" + path;
}

inline void free_job(bvi_batch_job &job)
{
    std::free(job.name);
    std::free(job.asset);
    std::free(job.output);
    std::free(job.reference);
    std::free(job.environment);
    std::free(job.error);
    std::free(job.animation);
    std::free(job.variant);
    job = bvi_batch_job{};
}

inline void free_jobs(std::vector<bvi_batch_job> &jobs)
{
    for (bvi_batch_job &job : jobs) {
        free_job(job);
    }
    jobs.clear();
}

// The jobs (and skipped entries) moved into `out`, which then owns their strings.
bv_result hand_over(std::vector<bvi_batch_job> &jobs, std::vector<bvi_skipped_job> &skipped,
                    const char *path, bvi_batch_file *out);

} // namespace bvi_batch

#endif
