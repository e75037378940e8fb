"""\\brief Plots billow's smoothing kernels (W and dW/dr against q = r/h, 1D/2D/3D) from the
CSV that build/bin/billow_kernel_table prints. Usage: kernels.py TABLE.csv OUT.png"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

table = np.genfromtxt(sys.argv[1], delimiter=",", names=True, dtype=None, encoding="utf-8")
kernels = list(dict.fromkeys(table["kernel"]))
fig, axes = plt.subplots(2, 3, figsize=(12, 6.5), sharex=True)
for col, dim in enumerate((1, 2, 3)):
    for name in kernels:
        rows = table[(table["kernel"] == name) & (table["dim"] == dim)]
        axes[0, col].plot(rows["q"], rows["W"], label=name)
        axes[1, col].plot(rows["q"], rows["dWdr"], label=name)
    axes[0, col].set_title(f"{dim}D")
    axes[1, col].set_xlabel("q = r / h (support 2h)")
axes[0, 0].set_ylabel("W h^d")
axes[1, 0].set_ylabel("dW/dr h^(d+1)")
axes[0, 2].legend(fontsize=8)
for ax in axes.flat:
    ax.axvline(2.0, color="0.7", lw=0.8)
    ax.grid(alpha=0.3)
fig.suptitle("billow smoothing kernels (each normalised to unit integral in its dimension)")
fig.tight_layout()
fig.savefig(sys.argv[2], dpi=110)
print(f"wrote {sys.argv[2]}")
