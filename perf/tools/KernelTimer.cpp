//! \brief A Kokkos Tools library that times every kernel (parallel_for, _reduce, _scan) and every
//! profiling region by label, and prints the table at Kokkos::finalize: where a run's time goes.
//!
//! Usage: KOKKOS_PROFILE_LIBRARY=build/lib/libbillow_kernel_timer.so billow run DECK
//! (or --kokkos-tools-library=...). Kernels run synchronously on the OpenMP and Serial back
//! ends, so end - begin is the kernel's time; on GPUs the passes fence before they return.
//! Regions nest (a pass holds its halo exchange): each row gives the inclusive time and the
//! time outside nested regions ("self"). With BILLOW_KERNEL_TIMER_FILE=PATH the tables go to
//! PATH.<rank> (the MPI rank from Open MPI's or PMIx's environment) instead of stderr.
//! Host-side tool code, never compiled into billow itself.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Entry {
    double seconds = 0.0; // total time
    double self = 0.0;    // time outside nested regions
    long calls = 0;       // times it ran
};

// An open region: its label, start, and the time spent in regions nested inside it.
struct OpenRegion {
    std::string name;
    Clock::time_point start;
    double nested = 0.0;
};

std::map<std::string, Entry> g_kernels, g_regions;
std::vector<std::pair<std::string, Clock::time_point>> g_open_kernels; // by kernel id
std::vector<OpenRegion> g_region_stack;
std::FILE* g_out = stderr;
Clock::time_point g_start;

void begin(const char* name, std::uint64_t* id) {
    *id = g_open_kernels.size();
    g_open_kernels.emplace_back(name, Clock::now());
}

void end(std::uint64_t id) {
    auto& open = g_open_kernels.at(id);
    auto& e = g_kernels[open.first];
    e.seconds += std::chrono::duration<double>(Clock::now() - open.second).count();
    ++e.calls;
    if (id + 1 == g_open_kernels.size())
        g_open_kernels.pop_back();
}

void print(const char* title, const std::map<std::string, Entry>& table, double total) {
    std::vector<std::pair<std::string, Entry>> rows(table.begin(), table.end());
    std::sort(rows.begin(), rows.end(),
              [](const auto& a, const auto& b) { return a.second.seconds > b.second.seconds; });
    std::fprintf(g_out, "%-60s %10s %10s %7s %8s\n", title, "seconds", "self", "% run", "calls");
    for (const auto& r : rows)
        std::fprintf(g_out, "%-60s %10.4f %10.4f %6.1f%% %8ld\n", r.first.c_str(), r.second.seconds,
                     r.second.self, 100.0 * r.second.seconds / total, r.second.calls);
}

// The MPI rank of this process from the launcher's environment (0 without one).
const char* rankOfProcess() {
    for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
        if (const char* value = std::getenv(name))
            return value;
    return "0";
}

} // namespace

extern "C" {

void kokkosp_init_library(int, std::uint64_t, std::uint32_t, void*) {
    g_start = Clock::now();
}

void kokkosp_finalize_library() {
    const double total = std::chrono::duration<double>(Clock::now() - g_start).count();
    if (const char* path = std::getenv("BILLOW_KERNEL_TIMER_FILE")) {
        const std::string name = std::string(path) + "." + rankOfProcess();
        if (std::FILE* f = std::fopen(name.c_str(), "w"))
            g_out = f;
    }
    std::fprintf(g_out, "\nbillow kernel timer: %.3f s from Kokkos::initialize to finalize\n",
                 total);
    print("region", g_regions, total);
    std::fprintf(g_out, "\n");
    print("kernel", g_kernels, total);
    if (g_out != stderr)
        std::fclose(g_out);
}

void kokkosp_begin_parallel_for(const char* name, std::uint32_t, std::uint64_t* id) {
    begin(name, id);
}
void kokkosp_end_parallel_for(std::uint64_t id) {
    end(id);
}
void kokkosp_begin_parallel_reduce(const char* name, std::uint32_t, std::uint64_t* id) {
    begin(name, id);
}
void kokkosp_end_parallel_reduce(std::uint64_t id) {
    end(id);
}
void kokkosp_begin_parallel_scan(const char* name, std::uint32_t, std::uint64_t* id) {
    begin(name, id);
}
void kokkosp_end_parallel_scan(std::uint64_t id) {
    end(id);
}

void kokkosp_push_profile_region(const char* name) {
    g_region_stack.push_back({name, Clock::now(), 0.0});
}
void kokkosp_pop_profile_region() {
    if (g_region_stack.empty())
        return;
    const OpenRegion open = g_region_stack.back();
    g_region_stack.pop_back();
    const double seconds = std::chrono::duration<double>(Clock::now() - open.start).count();
    auto& e = g_regions[open.name];
    e.seconds += seconds;
    e.self += seconds - open.nested;
    ++e.calls;
    if (!g_region_stack.empty())
        g_region_stack.back().nested += seconds;
}

} // extern "C"
