// docs/diagram.xsd against the files: every diagram and model the project ships, and this
// folder's data, must validate with xmllint and load; files the loader rejects for their
// structure must fail the schema too, so that the schema is not vacuous.

#include <gtest/gtest.h>

#include <filesystem>

#include "blocks/standard_blocks.h"
#include "core/loader/spec_parser.h"
#include "core/loader/xml_source.h"
#include "tests/loader/loader_test_util.h"
#include "tests/support/xml_schema.h"

namespace blocksim::loader_test {
namespace {

namespace fs = std::filesystem;

// Validates `file` against docs/diagram.xsd.
test_support::SchemaValidation Validate(const std::string& file) {
  return test_support::ValidateAgainstSchema("diagram.xsd", file);
}

std::vector<std::string> XmlFilesUnder(const std::string& relative) {
  std::vector<std::string> files;
  const fs::path dir = fs::path(test_support::SourceDir()) / relative;
  if (!fs::is_directory(dir)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".xml") {
      files.push_back(entry.path().string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(SchemaTest, TestDataValidates) {
  const std::vector<std::string> files = XmlFilesUnder("tests/loader/data");
  ASSERT_FALSE(files.empty());
  for (const std::string& file : files) {
    const test_support::SchemaValidation validation = Validate(file);
    EXPECT_TRUE(validation.valid) << validation.output;
  }
}

TEST(SchemaTest, ShippedDiagramsAndModelsValidate) {
  for (const std::string folder : {"diagrams", "models"}) {
    const std::vector<std::string> files = XmlFilesUnder(folder);
    ASSERT_FALSE(files.empty()) << folder;
    for (const std::string& file : files) {
      const test_support::SchemaValidation validation = Validate(file);
      EXPECT_TRUE(validation.valid) << validation.output;
    }
  }
}

TEST(SchemaTest, ShippedDiagramsLoadAndCompileWithTheStandardBlocks) {
  for (const std::string& file : XmlFilesUnder("diagrams")) {
    try {
      LoadedFile loaded_file = LoadDiagram(file, StandardBlocks());
      CompileLoaded(std::move(loaded_file.diagram), loaded_file.loaded);
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
  for (const std::string& file : XmlFilesUnder("models")) {
    try {
      EXPECT_EQ(ParseSpec(XmlSource::Read(file)).kind, FileKind::kModel) << file;
    } catch (const Error& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(SchemaTest, RejectsWhatTheLoaderRejectsForItsStructure) {
  test_support::ScratchDir files;
  const std::vector<std::string> invalid = {
      "<diagram><blocs/></diagram>",
      "<diagram><blocks/><parameters/></diagram>",
      "<diagram><blocks><block type=\"Gain\"/></blocks></diagram>",
      "<diagram><connections><connect from=\"a.y\"/></connections></diagram>",
      "<diagram><connections><connect from=\"a\" to=\"b.u\"/></connections></diagram>",
      "<diagram><parameters><parameter name=\"2x\" value=\"1\"/></parameters></diagram>",
      "<diagram><parameters><parameter name=\"a\"/></parameters></diagram>",
      "<diagram><simulation stepsize=\"1\"/></diagram>",
      "<diagram><log><signal port=\"m.y\" element=\"-1\"/></log></diagram>",
      "<diagram><figure file=\"f.png\"/></diagram>",
      "<diagram><figure file=\"f.png\"><axes><line signal=\"w\" color=\"teal\"/></axes>"
      "</figure></diagram>",
      "<model><ports><port name=\"r\"/></ports></model>",
      "<model><simulation/></model>",
  };
  for (size_t i = 0; i < invalid.size(); ++i) {
    const std::string path = files.Write("bad" + std::to_string(i) + ".xml", invalid[i]);
    EXPECT_FALSE(Validate(path).valid) << invalid[i];
    EXPECT_THROW(Load(path), Error) << invalid[i];
  }
}

}  // namespace
}  // namespace blocksim::loader_test
