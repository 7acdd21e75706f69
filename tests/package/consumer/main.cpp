// Builds a quarter circle with the installed kernel and prints its midpoint.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "castel/conics.hpp"
#include "castel/json/document_json.hpp"

int main() {
  const auto arc = castel::circular_arc({{0, 0}}, 1.0, 0.0, std::numbers::pi / 2);
  const auto p = arc.evaluate(0.5);
  castel::DocumentOf<2> doc;
  doc.curves.emplace_back("arc", castel::BezierSource<2>{arc.poles(), arc.weights()});
  const auto text = castel::json::write_document(doc);
  std::printf("%.17g %.17g %zu\n", p[0], p[1], text.size());
  return std::fabs(p[0] - std::sqrt(0.5)) < 1e-15 ? 0 : 1;
}
