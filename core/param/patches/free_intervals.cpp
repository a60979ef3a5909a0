// The free parts of the level sides at rims that carry zeros (the torus with holes): there a cylinder's
// side is partly the rim and partly glued across the level curves that leave the rim at its zeros.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/common/log.h"
#include "core/param/patches/internal.h"

namespace ps::param::patches {

std::vector<FreeInterval> free_intervals(const CutInput& in, const Levels& lv, const Pieces& pc, const Rectangles& r,
                                         const std::vector<double>& period) {
  std::vector<FreeInterval> frees;
  for (std::size_t l = 0; l < in.form.loops.size(); ++l) {
    if (lv.rim_level[l] < 0) continue;
    const std::vector<int>& loop = in.form.loops[l];
    for (std::size_t a = 0; a < loop.size(); ++a) {
      const std::size_t i = std::size_t(loop[a]);
      const int piece = pc.label[i], side = lv.rim_side[i];
      const double t = r.theta[i].x();
      if (!frees.empty()) {
        FreeInterval& f = frees.back();
        const double P = period[std::size_t(piece)];
        if (a > 0 && f.piece == piece && f.side == side && std::min(std::abs(t - f.first), std::abs(t - f.last)) < 0.5 * P) {
          f.first = std::min(f.first, t), f.last = std::max(f.last, t);
          continue;
        }
      }
      frees.push_back({piece, side, t, t});
    }
  }
  for (const FreeInterval& f : frees)
    log::detail("patches: free interval of piece " + std::to_string(f.piece) + " side " + std::to_string(f.side) +
                ": θ1 " + std::to_string(f.first) + " .. " + std::to_string(f.last));
  return frees;
}

}  // namespace ps::param::patches
