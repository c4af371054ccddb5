// The studies the project ships (studies/paper) and this folder's data: they validate
// against docs/study.xsd, parse, and their runs load on their diagrams with every varied name
// and kept signal found; files the parser rejects for their structure fail the schema too, so
// the schema is not vacuous; and every example in docs/study-format.md is one of these files,
// verbatim.

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "blocks/standard_blocks.h"
#include "core/base/numbers.h"
#include "core/loader/diagram_loader.h"
#include "core/loader/study_parser.h"
#include "core/loader/xml_source.h"
#include "core/study/study_runs.h"
#include "tests/study/study_file_util.h"
#include "tests/support/xml_schema.h"

namespace blocksim::study_test {
namespace {

namespace fs = std::filesystem;

// Validates `file` against docs/study.xsd.
test_support::SchemaValidation Validate(const std::string& file) {
  return test_support::ValidateAgainstSchema("study.xsd", file);
}

// The study files of a folder (not its subfolders, where the diagrams they name may live).
std::vector<std::string> StudiesIn(const std::string& relative) {
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(fs::path(test_support::SourceDir()) / relative)) {
    if (entry.is_regular_file() && entry.path().extension() == ".xml") {
      files.push_back(fs::path(relative) / entry.path().filename());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<std::string> AllStudies() {
  std::vector<std::string> files = StudiesIn("studies/paper");
  const std::vector<std::string> data = StudiesIn("tests/study/data");
  files.insert(files.end(), data.begin(), data.end());
  return files;
}

TEST(ShippedStudiesTest, ValidateAgainstTheSchemaAndParse) {
  ASSERT_GE(StudiesIn("studies/paper").size(), 3u);
  for (const std::string& file : AllStudies()) {
    const test_support::SchemaValidation validation =
        Validate(test_support::SourceDir() + "/" + file);
    EXPECT_TRUE(validation.valid) << validation.output;
    EXPECT_NO_THROW(ParseStudy(XmlSource::Read(test_support::SourceDir() + "/" + file))) << file;
  }
}

TEST(ShippedStudiesTest, StructuralErrorsFailTheSchemaToo) {
  StudyFiles files;
  const std::string grid = R"(<grid><parameter name="x" values="1"/></grid>)";
  for (const std::string& text : std::vector<std::string>{
           "<study/>",                                                  // no diagram
           "<study diagram=\"d.xml\" runs=\"3\">" + grid + "</study>",  // unknown attribute
           "<study diagram=\"d.xml\"><sweep/></study>",                 // unknown element
           "<study diagram=\"d.xml\"><seeds count=\"1\"/>" + grid + "</study>",  // order
           "<study diagram=\"d.xml\"><grid combine=\"product\"><parameter name=\"x\" "
           "values=\"1\"/></grid></study>",
           "<study diagram=\"d.xml\"><grid><parameter name=\"x\" values=\"a\"/></grid></study>",
           "<study diagram=\"d.xml\"><grid><parameter name=\"x\" linspace=\"0 1\"/></grid></study>",
           "<study diagram=\"d.xml\"><samples><parameter name=\"J\" uniform=\"0 1\"/></samples>"
           "</study>",  // no count
           "<study diagram=\"d.xml\"><seeds count=\"0\"/></study>",
           "<study diagram=\"d.xml\"><grid><parameter name=\"a..b\" values=\"1\"/></grid></study>",
           "<study diagram=\"d.xml\">" + grid +
               "<seeds count=\"2\"><parameter name=\"x\"/>"
               "</seeds></study>",  // varied and seeded
           "<study diagram=\"d.xml\">" + grid + "<keep decimate=\"0\" signals=\"y\"/></study>",
       }) {
    const std::string path = files.Write("s.xml", text);
    EXPECT_ANY_THROW(ParseStudy(XmlSource::Read(path))) << text;
    EXPECT_FALSE(Validate(path).valid) << text;
  }
}

// The overrides and seed of one run, as `blocksim sweep` will give them to the loader.
LoadOptions RunOptions(const RunPoint& run) {
  LoadOptions options;
  for (const auto& [name, value] : run.values)
    options.overrides.emplace_back(name, FormatNumber(value));
  for (const auto& [name, seed] : run.seeds)
    options.overrides.emplace_back(name, std::to_string(seed));
  options.seed = run.run_seed;
  return options;
}

TEST(ShippedStudiesTest, RunsLoadOnTheirDiagramsWithEveryNameAndSignalFound) {
  // The check has teeth: a name the diagram lacks makes the load fail.
  RunPoint misnamed;
  misnamed.values = {{"nleso.omega00", 35}};
  EXPECT_THROW(LoadDiagram(test_support::SourceDir() + "/diagrams/paper/fig4_disturbance.xml",
                           StandardBlocks(), RunOptions(misnamed)),
               Error);
  for (const std::string& file : AllStudies()) {
    const StudyDefinition study =
        ParseStudy(XmlSource::Read(test_support::SourceDir() + "/" + file)).definition;
    const int runs = RunCount(study);
    for (const int k : {0, runs - 1}) {
      try {
        LoadedFile loaded =
            LoadDiagram(study.diagram, StandardBlocks(), RunOptions(StudyRun(study, k)));
        for (const std::string& signal : study.keep.signals) {
          EXPECT_TRUE(std::any_of(loaded.loaded.logs.begin(), loaded.loaded.logs.end(),
                                  [&](const LogRequest& log) { return log.name == signal; }))
              << file << " keeps signal '" << signal << "', which its diagram does not log";
        }
        CompileLoaded(std::move(loaded.diagram), loaded.loaded);
      } catch (const Error& e) {
        ADD_FAILURE() << file << " run " << k << ": " << e.what();
      }
    }
  }
}

// Every xml block of docs/study-format.md comes after a line naming its file in backticks:
// "`studies/paper/omega0_sweep.xml`:" for the whole file, "From `...`:" for whole lines
// of it (the docs test's marker between them, docs/README.md, is skipped).
TEST(ShippedStudiesTest, DocumentationExamplesAreTheseFilesVerbatim) {
  std::istringstream doc(
      test_support::ReadFile(test_support::SourceDir() + "/docs/study-format.md"));
  std::vector<std::string> shown;
  std::string previous;  // the last non-blank line before a block
  for (std::string line; std::getline(doc, line);) {
    if (line != "```xml") {
      if (!line.empty() && !line.starts_with("<!--")) previous = line;
      continue;
    }
    const std::size_t open = previous.find('`');
    const std::size_t close = previous.find('`', open + 1);
    ASSERT_TRUE(open != std::string::npos && close != std::string::npos)
        << "an xml block without its file named before it, after: " << previous;
    const std::string file = previous.substr(open + 1, close - open - 1);
    std::string block;
    for (std::string text; std::getline(doc, text) && text != "```";) block += text + "\n";
    const std::string text = test_support::ReadFile(test_support::SourceDir() + "/" + file);
    if (previous.starts_with("From ")) {
      EXPECT_NE(("\n" + text).find("\n" + block), std::string::npos)
          << "not whole lines of " << file << ":\n"
          << block;
    } else {
      EXPECT_EQ(block, text) << file;
      shown.push_back(file);
    }
  }
  for (const std::string& file : AllStudies()) {
    EXPECT_NE(std::find(shown.begin(), shown.end(), file), shown.end())
        << file << " is not shown whole in docs/study-format.md";
  }
}

}  // namespace
}  // namespace blocksim::study_test
