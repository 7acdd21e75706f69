// OCCT's global settings (Interface_Static) set for a scope: castel's reading and writing
// leave the other OCCT readers and writers of the process as they were.
#pragma once

#include <Interface_Static.hxx>

#include <string>

#include "castel/error.hpp"

namespace castel::occt::detail {

class StaticSetting {
 public:
  StaticSetting(const char* name, const std::string& value) : name_(name) {
    const char* old = Interface_Static::CVal(name);
    if (old != nullptr) old_ = old;
    if (!Interface_Static::SetCVal(name, value.c_str()))
      throw Error(std::string("OCCT refuses ") + name + " = " + value);
  }
  ~StaticSetting() {
    if (!old_.empty()) Interface_Static::SetCVal(name_, old_.c_str());
  }
  StaticSetting(const StaticSetting&) = delete;
  StaticSetting& operator=(const StaticSetting&) = delete;

 private:
  const char* name_;
  std::string old_;
};

}  // namespace castel::occt::detail
