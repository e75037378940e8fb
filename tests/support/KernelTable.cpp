//! \brief Prints billow's smoothing kernels as CSV (kernel, dim, q = r/h, W h^d, dW/dr h^(d+1))
//! for docs/plots/kernels.py: the documentation plots the compiled code, not a re-derivation.
#include "smoothing/KernelList.hpp"

#include <cstdio>

namespace {

using namespace billow::kernels;

template <class Def, int Dim>
void table() {
    using K = SmoothingKernel<Def, Dim>;
    for (int k = 0; k <= 400; ++k) {
        const double q = 2.2 * k / 400.0; // past the support 2h, to show the cut-off
        // At h = 1 the values are W h^d and dW/dr h^(d+1) directly.
        std::printf("%s,%d,%.6f,%.10g,%.10g\n", Def::name, Dim, q, K::W(q, 1.0), K::dWdr(q, 1.0));
    }
}

template <class... Defs>
void all(KernelDefList<Defs...>) {
    (table<Defs, 1>(), ...);
    (table<Defs, 2>(), ...);
    (table<Defs, 3>(), ...);
}

} // namespace

int main() {
    std::printf("kernel,dim,q,W,dWdr\n");
    all(AllKernelDefs{});
    return 0;
}
