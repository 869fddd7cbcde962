#include "lkcalib/calib/registry.h"

#include <gtest/gtest.h>

#include <algorithm>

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

// Without a depth camera's intrinsics: "all" drops rt-depth, naming it; asked for by name
// it is refused and the list is left whole.
TEST(KeepMethodsWithoutDepthCamera, AllDropsRtDepthANamedOneIsRefused) {
  std::vector<std::string> all = ParseMethodList("all");
  ASSERT_NE(std::find(all.begin(), all.end(), "rt-depth"), all.end());
  const DepthCameraFilter dropped = KeepMethodsWithoutDepthCamera(true, &all);
  EXPECT_EQ(dropped.dropped, (std::vector<std::string>{"rt-depth"}));
  EXPECT_TRUE(dropped.refused.empty());
  EXPECT_EQ(std::find(all.begin(), all.end(), "rt-depth"), all.end());
  EXPECT_NE(std::find(all.begin(), all.end(), "rt"), all.end());

  std::vector<std::string> named = ParseMethodList("rt,rt-depth");
  const DepthCameraFilter refused = KeepMethodsWithoutDepthCamera(false, &named);
  EXPECT_EQ(refused.refused, "rt-depth");
  EXPECT_TRUE(refused.dropped.empty());
  EXPECT_EQ(named, (std::vector<std::string>{"rt", "rt-depth"}));

  std::vector<std::string> plain = ParseMethodList("linear,rt");
  EXPECT_TRUE(KeepMethodsWithoutDepthCamera(false, &plain).refused.empty());
  EXPECT_EQ(plain, (std::vector<std::string>{"linear", "rt"}));
}

}  // namespace
}  // namespace lkcalib
