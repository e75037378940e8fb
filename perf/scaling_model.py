"""Communication model of billow's strong scaling: predicted parallel efficiency per rank count.

Usage: python3 perf/scaling_model.py   (plain Python; prints the markdown table of docs/scaling.md)

Per step every rank computes its N/R particles at the measured rate and exchanges its ghosts:
  T_compute = (N / R) / rate
  T_halo    = B * G / bandwidth + M * latency_per_exchange
  E         = T_compute / (T_compute + T_halo)
with G the ghosts a rank receives (its domain grown by the halo width w on every side, minus
the domain), B the bytes each ghost carries per step over all passes, M the exchanges per step.
Lengths are in particle spacings: w = 1.1 (3 N_ngb / 4 pi)^(1/3), the search radius 2h(1+skin).
"""
import math

# Bytes per ghost per step (3D, SPH with conduction, all particles active): the fields the
# passes declare (src/hydro/sph/SphScheme.hpp, src/hydro/SharedSteps.hpp), doubles 8 B, ints 4.
BYTES = {
    "refresh (x, h)": 3 * 8 + 8,
    "density (m, v, div_prev, c, u)": 8 + 3 * 8 + 8 + 8 + 8,
    "force (m, h, v, rho, P, Omega, c, alpha, Balsara, u, alpha_c, step bins)":
        8 + 8 + 3 * 8 + 6 * 8 + 2 * 8 + 2 * 4,
    "wake-up (v, c, step bins)": 3 * 8 + 8 + 2 * 4,
}
B = sum(BYTES.values())
M = 2 + 5 + 13 + 4  # one exchange per field and pass
BANDWIDTH = 3e9      # bytes/s per rank: a 100 Gb/s link shared by 4 ranks
LATENCY = 2e-6       # s per message
NEIGHBOURS = 26      # ranks a domain touches (point-to-point exchange)


def halo_width(ngb):
    return 1.1 * (3 * ngb / (4 * math.pi)) ** (1.0 / 3.0)


def efficiency(n, ranks, rate, w, slab_height=None, all_to_all=False):
    """Predicted efficiency; slab_height: the box is that many spacings thick (Beck et al.'s
    256 x 256 x 8 box), so domains are columns and ghosts come from their four sides."""
    if slab_height:
        a = math.sqrt(n / (slab_height * ranks))
        ghosts = ((a + 2 * w) ** 2 - a * a) * slab_height
    else:
        s = (n / ranks) ** (1.0 / 3.0)
        ghosts = (s + 2 * w) ** 3 - s ** 3
    t_compute = n / ranks / rate
    latency = ranks * 1e-6 if all_to_all else NEIGHBOURS * LATENCY
    t_halo = B * ghosts / BANDWIDTH + M * latency
    return ghosts / (n / ranks), t_compute / (t_compute + t_halo)


def main():
    print(f"Bytes per ghost per step: {B} ({', '.join(f'{k}: {v}' for k, v in BYTES.items())});"
          f" {M} exchanges per step.\n")
    cases = [
        ("774k, 295 ngb (thesis 3D KHI)", 774144, 295, 8.0),
        ("10^8, 295 ngb (cube)", 1e8, 295, None),
    ]
    print("| problem | rate per core | ranks | ghosts per local | E (neighbour messages) "
          "| E (all-to-all, as now) |")
    print("|---|---|---|---|---|---|")
    for name, n, ngb, slab in cases:
        w = halo_width(ngb)
        for rate in (45e3, 450e3):
            for ranks in (16, 64, 256, 1024):
                g, e_nb = efficiency(n, ranks, rate, w, slab)
                _, e_a2a = efficiency(n, ranks, rate, w, slab, all_to_all=True)
                print(f"| {name} | {rate / 1e3:.0f} k/s | {ranks} | {g:.2f} | {e_nb:.2f} "
                      f"| {e_a2a:.2f} |")


if __name__ == "__main__":
    main()
