#include "lkcalib/calib/registry.h"

#include <gtest/gtest.h>

#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

TEST(ParseMethodList, AllIsEveryBuiltMethodInPaperOrder) {
#ifdef LKCALIB_HAVE_IPOPT
  const std::vector<std::string> expected = {"linear", "t", "rt", "rt-ipopt", "beam", "rt-depth"};
#else
  const std::vector<std::string> expected = {"linear", "t", "rt", "beam", "rt-depth"};
#endif
  EXPECT_EQ(ParseMethodList("all"), expected);
}

TEST(SolverTable, EveryRowHasANameAPaperColumnAndASolverOrAReason) {
  for (const SolverSpec& spec : SolverTable()) {
    EXPECT_NE(std::string(spec.name), "");
    EXPECT_NE(std::string(spec.paper_name), "") << spec.name;
    if (!spec.available()) EXPECT_NE(std::string(spec.not_built_reason), "") << spec.name;
    EXPECT_EQ(FindSolver(spec.name), &spec);
  }
  EXPECT_EQ(FindSolver("nope"), nullptr);
}

TEST(ParseMethodList, ErrorsNameTheFieldTheListCameFrom) {
  try {
    ParseMethodList("rt,foo", "experiment.yaml: methods");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("experiment.yaml: methods: unknown method 'foo'", 0), 0u)
        << e.what();
  }
}

TEST(ParseMethodList, ListIsOrderedAndDeduplicated) {
  EXPECT_EQ(ParseMethodList("beam, rt,beam,linear"),
            (std::vector<std::string>{"linear", "rt", "beam"}));
}

TEST(ParseMethodList, UnknownMethodIsAnInputError) {
  try {
    ParseMethodList("rt,foo");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'foo'"), std::string::npos);
  }
  EXPECT_THROW(ParseMethodList(""), InputError);
}

}  // namespace
}  // namespace lkcalib
