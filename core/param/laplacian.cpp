#include "core/param/laplacian.h"

#include <numeric>

#include "core/common/error.h"

namespace ps::param {

Laplacian make_laplacian(const pointcloud::Cloud& cloud, const std::string& kind, int k) {
  if (kind == "robust") {
    RobustLaplacianOptions o;
    o.k = k;
    return robust_laplacian(cloud, o);
  }
  if (kind == "umbrella") return umbrella_laplacian(cloud, k);
  throw Error("invalid laplacian '" + kind + "', expected one of: robust, umbrella");
}

std::vector<int> components(const Eigen::SparseMatrix<double>& L, int* count) {
  const int n = int(L.rows());
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int a) {
    while (parent[std::size_t(a)] != a) a = parent[std::size_t(a)] = parent[std::size_t(parent[std::size_t(a)])];
    return a;
  };
  for (int c = 0; c < L.outerSize(); ++c)
    for (Eigen::SparseMatrix<double>::InnerIterator it(L, c); it; ++it) {
      if (it.value() == 0) continue;
      const int a = find(int(it.row())), b = find(int(it.col()));
      if (a != b) parent[std::size_t(std::max(a, b))] = std::min(a, b);
    }
  std::vector<int> label(static_cast<std::size_t>(n), -1), id(static_cast<std::size_t>(n), -1);
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const int r = find(i);
    if (id[std::size_t(r)] < 0) id[std::size_t(r)] = m++;
    label[std::size_t(i)] = id[std::size_t(r)];
  }
  if (count) *count = m;
  return label;
}

}  // namespace ps::param
