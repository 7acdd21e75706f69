// The one main of every test suite (Boost.Test, linked dynamically), compiled once: each
// test_<module>.cpp holds only its cases. The master suite is named for the executable,
// test_<module> giving <module>, as BOOST_TEST_MODULE did in each file.
#include <boost/test/unit_test.hpp>
#include <string>

namespace {

std::string program;

bool name_master_suite() {
  std::string name = program.substr(program.find_last_of('/') + 1);
  if (name.rfind("test_", 0) == 0) name.erase(0, 5);
  boost::unit_test::framework::master_test_suite().p_name.value = name;
  return true;
}

}  // namespace

int main(int argc, char* argv[]) {
  program = argc > 0 ? argv[0] : "castel";
  return boost::unit_test::unit_test_main(&name_master_suite, argc, argv);
}
