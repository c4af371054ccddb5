// Names in a diagram that become files, folders or CSV columns: each is refused at load, at its
// file:line:column and naming its attribute, before anything is written.

#include "core/loader/output_names.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/loader/loader_test_util.h"

namespace blocksim::loader_test {
namespace {

TEST(OutputNamesTest, FileNamesArePlainNames) {
  EXPECT_FALSE(FileNameProblem("fig4_disturbance"));
  EXPECT_FALSE(FileNameProblem("run 2.v1"));
  for (const char* bad : {"", ".", "..", "a/b", "../x", "/abs", "a\\b", "a\nb", "a\x1b[2Jb"}) {
    EXPECT_TRUE(FileNameProblem(bad)) << bad;
  }
}

TEST(OutputNamesTest, RelativePathsStayBelowTheFolder) {
  EXPECT_FALSE(RelativePathProblem("x.png"));
  EXPECT_FALSE(RelativePathProblem("figures/x.png"));
  EXPECT_EQ(RelativePathProblem("/tmp/x.png").value_or(""),
            "is an absolute path; it must be relative to the output folder");
  EXPECT_EQ(RelativePathProblem("../x.png").value_or(""),
            "climbs out of the output folder with '..'");
  EXPECT_EQ(RelativePathProblem("a/../../x.png").value_or(""),
            "climbs out of the output folder with '..'");
  EXPECT_EQ(RelativePathProblem("a//x.png").value_or(""), "has an empty part between '/'");
  EXPECT_TRUE(RelativePathProblem("a/./x.png"));
  EXPECT_TRUE(RelativePathProblem("a\\..\\x.png"));
  EXPECT_TRUE(RelativePathProblem("x\t.png"));
}

TEST(OutputNamesTest, ColumnNamesKeepTheCsvHeaderIntact) {
  EXPECT_FALSE(ColumnNameProblem("omega"));
  EXPECT_FALSE(ColumnNameProblem("x[0]"));  // a clash with a vector is found after compiling
  EXPECT_FALSE(ColumnNameProblem("y (NLESO)"));
  for (const char* bad : {"", "time", "a,b", "a\"b", "a\nb", "a\rb"}) {
    EXPECT_TRUE(ColumnNameProblem(bad)) << bad;
  }
}

class OutputNamesLoadTest : public LoadFailureTest {
 protected:
  // A diagram whose only content is a logged signal and a figure of it.
  static std::string WithFigureFile(const std::string& file) {
    return "<diagram>\n  <log>\n    <signal port=\"m.y\" as=\"w\"/>\n  </log>\n  <figure file=\"" +
           file + "\">\n    <axes><line signal=\"w\"/></axes>\n  </figure>\n</diagram>\n";
  }
  static std::string WithLogName(const std::string& as) {
    return "<diagram>\n  <log>\n    <signal port=\"m.y\" as=\"" + as +
           "\"/>\n  </log>\n</diagram>\n";
  }
};

TEST_F(OutputNamesLoadTest, ADiagramNameThatIsAPathIsRefused) {
  EXPECT_TRUE(LoadFailsAt("<diagram name=\"../../x/y\"/>", "1:1",
                          {"attribute 'name' of <diagram>", "'../../x/y'", "path separator"}));
  EXPECT_TRUE(LoadFailsAt("<diagram name=\"..\"/>", "1:1", {"not a name"}));
  EXPECT_TRUE(LoadFailsAt("<diagram name=\"\"/>", "1:1", {"is empty"}));
}

TEST_F(OutputNamesLoadTest, FigureFilesOutsideTheOutputFolderAreRefused) {
  EXPECT_TRUE(LoadFailsAt(WithFigureFile("../p.png"), "5:3",
                          {"attribute 'file' of <figure>", "'../p.png'", "'..'"}));
  EXPECT_TRUE(LoadFailsAt(WithFigureFile("/tmp/p.png"), "5:3", {"absolute path"}));
  EXPECT_TRUE(LoadFailsAt(WithFigureFile("a/../../p.png"), "5:3", {"'..'"}));
  EXPECT_TRUE(LoadFailsAt(WithFigureFile("a&#9;b.png"), "5:3", {"control character"}));
}

TEST_F(OutputNamesLoadTest, LogNamesThatWouldBreakTheCsvAreRefused) {
  EXPECT_TRUE(LoadFailsAt(WithLogName("a,b"), "3:5",
                          {"attribute 'as' of <signal>", "'a,b'", "comma or a quote"}));
  EXPECT_TRUE(LoadFailsAt(WithLogName("a&quot;b"), "3:5", {"comma or a quote"}));
  EXPECT_TRUE(LoadFailsAt(WithLogName("a&#10;b"), "3:5", {"newline"}));
  EXPECT_TRUE(LoadFailsAt(WithLogName("time"), "3:5", {"first column"}));
  EXPECT_TRUE(LoadFailsAt(WithLogName(""), "3:5", {"is empty"}));
}

}  // namespace
}  // namespace blocksim::loader_test
