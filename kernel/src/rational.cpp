#include "castel/rational.hpp"

#include "castel/bezier.hpp"

namespace castel {

template <int D>
std::vector<Vec<D>> rational_derivatives(const std::vector<Vec<D + 1>>& h) {
  const int k = static_cast<int>(h.size()) - 1;
  std::vector<Vec<D>> c(h.size());
  const double w0 = h[0][D];
  for (int j = 0; j <= k; ++j) {
    Vec<D> v;
    for (int d = 0; d < D; ++d) v[d] = h[j][d];
    for (int i = 1; i <= j; ++i) v -= binomial(j, i) * h[i][D] * c[j - i];
    c[j] = v / w0;
  }
  return c;
}

template std::vector<Vec<2>> rational_derivatives<2>(const std::vector<Vec<3>>&);
template std::vector<Vec<3>> rational_derivatives<3>(const std::vector<Vec<4>>&);

}  // namespace castel
