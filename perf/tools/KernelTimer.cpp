//! \brief A Kokkos Tools library that times every kernel (parallel_for, _reduce, _scan) and every
//! profiling region by label, and prints the table at Kokkos::finalize: where a run's time goes.
//!
//! Usage: KOKKOS_PROFILE_LIBRARY=build/lib/libbillow_kernel_timer.so billow run DECK
//! (or --kokkos-tools-library=...). Kernels run synchronously on the OpenMP and Serial back
//! ends, so end - begin is the kernel's time; on GPUs the passes fence before they return.
//! Host-side tool code, never compiled into billow itself.
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

struct Entry {
    double seconds = 0.0; // total time
    long calls = 0;       // times it ran
};

std::map<std::string, Entry> g_kernels, g_regions;
std::vector<std::pair<std::string, Clock::time_point>> g_open_kernels; // by kernel id
std::vector<std::pair<std::string, Clock::time_point>> g_region_stack;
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
    std::fprintf(stderr, "%-60s %10s %7s %8s\n", title, "seconds", "% run", "calls");
    for (const auto& r : rows)
        std::fprintf(stderr, "%-60s %10.4f %6.1f%% %8ld\n", r.first.c_str(), r.second.seconds,
                     100.0 * r.second.seconds / total, r.second.calls);
}

} // namespace

extern "C" {

void kokkosp_init_library(int, std::uint64_t, std::uint32_t, void*) {
    g_start = Clock::now();
}

void kokkosp_finalize_library() {
    const double total = std::chrono::duration<double>(Clock::now() - g_start).count();
    std::fprintf(stderr, "\nbillow kernel timer: %.3f s from Kokkos::initialize to finalize\n",
                 total);
    print("region", g_regions, total);
    std::fprintf(stderr, "\n");
    print("kernel", g_kernels, total);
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
    g_region_stack.emplace_back(name, Clock::now());
}
void kokkosp_pop_profile_region() {
    if (g_region_stack.empty())
        return;
    auto& e = g_regions[g_region_stack.back().first];
    e.seconds += std::chrono::duration<double>(Clock::now() - g_region_stack.back().second).count();
    ++e.calls;
    g_region_stack.pop_back();
}

} // extern "C"
