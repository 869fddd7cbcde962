#include "lkcalib/calib/registry.h"

#include <gtest/gtest.h>

#include "lkcalib/common/error.h"

namespace lkcalib {
namespace {

TEST(ParseMethodList, AllIsEveryBuiltMethodInPaperOrder) {
  const std::vector<std::string> all = ParseMethodList("all");
  EXPECT_EQ(all, AvailableMethodNames());
  EXPECT_EQ(all.front(), "linear");
#ifdef LKCALIB_HAVE_IPOPT
  EXPECT_EQ(all.size(), 5u);
#endif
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
