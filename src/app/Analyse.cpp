//! \brief `billow analyse OUTDIR`.
#include "app/Analyse.hpp"

#include "analysis/KhiAnalysis.hpp"
#include "app/RunOptions.hpp"
#include "io/Deck.hpp"
#include "io/InitialConditions.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>

namespace billow {

int analyseRun(const std::string& directory, const std::vector<std::string>& overrides) {
    namespace fs = std::filesystem;
    const fs::path dir(directory);
    const fs::path deck_path = dir / "run.yaml";
    if (!fs::is_regular_file(deck_path))
        throw InputError(directory + ": no run.yaml (is this a billow output directory?)");
    io::Deck deck = io::Deck::fromFile(deck_path.string());
    for (const auto& o : overrides)
        deck.applyOverride(o);
    const SceneOptions scene = readSceneOptions(deck);
    const analysis::KhiOptions params = readKhiOptions(deck);

    std::vector<fs::path> snapshots;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        if (name.rfind("snapshot_", 0) == 0 && entry.path().extension() == ".hdf5" &&
            name != "snapshot_failure.hdf5")
            snapshots.push_back(entry.path());
    }
    std::sort(snapshots.begin(), snapshots.end());
    if (snapshots.empty())
        throw InputError(directory + ": no snapshot_*.hdf5 files to analyse");

    analysis::KhiAnalysis khi(params, scene.gamma);
    for (const auto& path : snapshots)
        khi.add(io::readSnapshot(path.string(), scene.dimension,
                                 analysis::KhiAnalysis::snapshotDatasets()),
                path.string());
    khi.write(directory);
    const auto s = khi.summary();
    std::printf("billow: analysed %zu snapshots in %s: d ln M/dt = %.6g and sigma(E_y) = %.6g "
                "over t in [%g, %g]; mean erf-fit nu = %.6g (%d fits); khi_*.csv written\n",
                snapshots.size(), directory.c_str(), s.mode_growth, s.energy_growth, s.growth_from,
                s.growth_to, s.nu_mean, s.nu_fits);
    return 0;
}

} // namespace billow
