// castel reports invalid input by throwing castel::Error. The kernel uses exceptions only,
// never error codes.
//
// Convention: a message about an argument starts with that argument's name and the index
// of the value at fault (`poles[4][1] is NaN`, `knots[5] = 0.3 < knots[4] = 0.4`), so that
// a reader of a nested document can prefix where the argument came from
// (`curves[2].poles[4][1] is NaN`) with within().
#pragma once

#include <stdexcept>
#include <string>

namespace castel {

class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

/// The same error, located inside `where` (`curves[2]`).
inline Error within(const std::string& where, const Error& inner) {
  return Error(where + "." + inner.what());
}

}  // namespace castel
