#include "draw_arguments.hpp"

#include <DBRep.hxx>
#include <DrawTrSurf.hxx>
#include <Standard_Failure.hxx>

#include <cmath>
#include <cstdlib>
#include <exception>
#include <new>

#include "castel/format.hpp"

namespace castel::draw {

double parse_number(const char* option, const char* text) {
  char* end = nullptr;
  const double x = std::strtod(text, &end);
  if (end == text || *end != '\0' || !std::isfinite(x))
    throw UsageError(std::string(option) + " = '" + text + "' is not a finite number");
  return x;
}

double parse_positive(const char* option, const char* text) {
  const double x = parse_number(option, text);
  if (!(x > 0)) throw UsageError(std::string(option) + " = " + fmt_number(x) + " must be > 0");
  return x;
}

Handle(Geom_Curve) curve_variable(const char* name) {
  Standard_CString n = name;
  return DrawTrSurf::GetCurve(n);
}

TopoDS_Shape shape_variable(const char* name) {
  Standard_CString n = name;
  return DBRep::Get(n, TopAbs_SHAPE, Standard_False);
}

void print(Draw_Interpretor& di, std::string text) {
  if (!text.empty() && text.back() == '\n') text.pop_back();
  di << text.c_str();
}

int run_command(Draw_Interpretor& di, const char* command, const char* usage, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    print(di, std::string(command) + ": " + e.what() + "\nusage: " + usage);
  } catch (const Error& e) {
    print(di, std::string(command) + ": " + e.what());
  } catch (const Standard_Failure& e) {
    print(di, std::string(command) + ": OCCT: " + e.DynamicType()->Name() + ": " + e.GetMessageString());
  } catch (const std::bad_alloc&) {
    print(di, std::string(command) + ": out of memory");
  } catch (const std::exception& e) {
    print(di, std::string(command) + ": internal: " + e.what());
  }
  return 1;
}

}  // namespace castel::draw
