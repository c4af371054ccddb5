// Docs that run: every fenced block of README.md and docs/*.md is run or checked as the marker
// before it says (docs/README.md defines the markers). Each doc is followed in order, as a reader
// would, in its own copy of the source tree, so that a doc's commands see the files its earlier
// commands wrote and nothing is written into the source tree. The copy's build/ holds this
// build's programs, and every command runs after the README's line that puts them on PATH.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <pugixml.hpp>
#include <regex>
#include <set>
#include <sstream>

#include "core/loader/study_parser.h"
#include "core/loader/xml_source.h"
#include "tests/docs/doc_blocks.h"
#include "tests/docs/output_match.h"
#include "tests/support/scratch_dir.h"
#include "tests/support/source_tree.h"
#include "tests/support/xml_schema.h"

namespace blocksim::docs_test {
namespace {

namespace fs = std::filesystem;

// The README's line that puts blocksim and the renderer demo on PATH after the set-up.
const std::string kPathLine = R"(export PATH="$PWD/build/apps:$PWD/build/renderer:$PATH")";

// Every Markdown file a user reads; DocsAreListed keeps this list complete.
const std::vector<std::string> kDocs = {
    "README.md",        "docs/README.md",       "docs/blocks.md",
    "docs/cli.md",      "docs/cluster.md",      "docs/diagram-format.md",
    "docs/engine.md",   "docs/hardening.md",    "docs/performance.md",
    "docs/renderer.md", "docs/reproduction.md", "docs/study-format.md"};

std::vector<DocBlock> BlocksOf(const std::string& doc) {
  return ExtractBlocks(doc, test_support::ReadFile(test_support::SourceDir() + "/" + doc));
}

// The source tree without its version control, build folders and outputs.
void CopyTree(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const fs::directory_entry& entry : fs::directory_iterator(from)) {
    const std::string name = entry.path().filename().string();
    if (name == ".git" || name.rfind("build", 0) == 0 || name == "out" || name == "install") {
      continue;
    }
    fs::copy(entry.path(), to / name, fs::copy_options::recursive);
  }
}

struct ShellRun {
  const DocBlock* block = nullptr;
  bool ran = false;
  int exit_code = 0;
  std::string output;  // stdout and stderr, interleaved as a terminal shows them
};

// Follows one doc: runs its shell blocks and checks its other blocks, in order.
class DocReader {
 public:
  explicit DocReader(const test_support::ScratchDir& scratch)
      : scratch_(scratch), tree_(scratch.path() + "/tree") {
    CopyTree(test_support::SourceDir(), tree_);
    // Only the programs: a doc command must not reach the build itself.
    for (const std::string program : {"apps/blocksim", "renderer/blocksim_render_demo"}) {
      fs::create_directories(fs::path(tree_ + "/build/" + program).parent_path());
      fs::create_symlink(std::string(BLOCKSIM_BUILD_DIR) + "/" + program,
                         tree_ + "/build/" + program);
    }
  }

  void Check(const DocBlock& block) {
    const MarkerKind kind = block.marker.kind;
    if (kind == MarkerKind::kIllustrative) return;
    if (kind == MarkerKind::kOutput) return CheckOutput(block);
    if (kind == MarkerKind::kCopyOf || kind == MarkerKind::kExcerptOf) CheckQuoted(block);
    if (block.language == "sh") return RunShell(block);
    if (block.language == "xml") return CheckXml(block);
    if (block.language == "json") return CheckJson(block);
    if (block.language.empty()) {
      ADD_FAILURE() << Where(block) << ": a block without a language (sh, xml, json, text...)";
    }
  }

 private:
  void RunShell(const DocBlock& block) {
    last_ = {&block, false, 0, ""};
    if (block.marker.kind == MarkerKind::kNotRun) return;
    const int expected =
        block.marker.kind == MarkerKind::kExit ? std::stoi(block.marker.argument) : 0;
    const std::string script =
        scratch_.Write("command.sh", "set -eo pipefail\n" + kPathLine + "\n" + block.text);
    const std::string output = scratch_.path() + "/output";
    const std::string command =
        "cd '" + tree_ + "' && timeout 900 bash '" + script + "' >'" + output + "' 2>&1 </dev/null";
    const int status = std::system(command.c_str());
    last_.ran = true;
    last_.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    last_.output = test_support::ReadFile(output);
    EXPECT_EQ(last_.exit_code, expected)
        << Where(block) << ": the commands\n"
        << block.text << "exit with " << last_.exit_code << ", printing\n"
        << last_.output;
  }

  void CheckOutput(const DocBlock& block) {
    if (!last_.block) {
      ADD_FAILURE() << Where(block) << ": an output block with no shell block before it";
      return;
    }
    if (!last_.ran) {
      ADD_FAILURE() << Where(block) << ": the output of " << Where(*last_.block)
                    << ", which is not run: mark it illustrative, with the reason";
      return;
    }
    EXPECT_TRUE(OutputMatches(block.text, last_.output, block.marker.varies))
        << Where(block) << ": the doc shows\n"
        << block.text << "but " << Where(*last_.block) << " prints\n"
        << last_.output;
  }

  // A copy is the whole file; an excerpt is lines of it in order, each as the file has it but
  // for its indentation, consecutive except where the excerpt says `...`.
  void CheckQuoted(const DocBlock& block) {
    const std::string quoted = test_support::ReadFile(tree_ + "/" + block.marker.argument);
    if (quoted.empty()) {
      ADD_FAILURE() << Where(block) << ": no file " << block.marker.argument;
    } else if (block.marker.kind == MarkerKind::kCopyOf) {
      EXPECT_EQ(block.text, quoted) << Where(block) << ": not a copy of " << block.marker.argument;
    } else {
      EXPECT_TRUE(OutputMatches("...\n" + Unindented(block.text) + "...\n", Unindented(quoted), ""))
          << Where(block) << ": not lines of " << block.marker.argument;
    }
  }

  static std::string Unindented(const std::string& text) {
    std::istringstream in(text);
    std::string line, unindented;
    while (std::getline(in, line)) {
      line.erase(0, line.find_first_not_of(" \t"));
      unindented += line + "\n";
    }
    return unindented;
  }

  void CheckXml(const DocBlock& block) {
    const MarkerKind kind = block.marker.kind;
    if (kind == MarkerKind::kFragment || kind == MarkerKind::kExcerptOf) {
      pugi::xml_document document;
      const pugi::xml_parse_result parsed =
          document.load_string(("<fragment>\n" + block.text + "</fragment>").c_str());
      EXPECT_TRUE(parsed) << Where(block) << ": not well-formed XML: " << parsed.description();
      return;
    }
    if (kind == MarkerKind::kCopyOf) return ValidateDocument(block, block.marker.argument);
    std::string file = "doc-" + std::to_string(block.line) + ".xml";
    if (kind == MarkerKind::kSaveAs) {
      file = block.marker.argument;
      // An example saved over a shipped file would hide what the doc shows.
      EXPECT_FALSE(fs::exists(tree_ + "/" + file))
          << Where(block) << ": " << file << " is a file of the project";
    }
    fs::create_directories(fs::path(tree_ + "/" + file).parent_path());
    std::ofstream(tree_ + "/" + file, std::ios::binary) << block.text;
    ValidateDocument(block, file);
  }

  // A diagram validates with blocksim validate, a study parses (its diagram included), a model
  // matches the schema.
  void ValidateDocument(const DocBlock& block, const std::string& file) {
    pugi::xml_document document;
    const std::string path = tree_ + "/" + file;
    if (!document.load_file(path.c_str())) {
      ADD_FAILURE() << Where(block) << ": not well-formed XML";
      return;
    }
    const std::string root = document.document_element().name();
    if (root == "diagram" && block.marker.kind == MarkerKind::kSaveAs) {
      ExpectOwnOutputFolder(block, document.document_element().attribute("name").value());
    }
    if (root == "diagram") {
      DocBlock validate = block;
      validate.text = "blocksim validate '" + file + "'\n";
      RunShell(validate);
      EXPECT_EQ(last_.output, file + ": ok\n") << Where(block);
    } else if (root == "study") {
      try {
        ParseStudy(XmlSource::Read(path));
      } catch (const std::exception& error) {
        ADD_FAILURE() << Where(block) << ": " << error.what();
      }
    } else if (root == "model") {
      const test_support::SchemaValidation checked =
          test_support::ValidateAgainstSchema("diagram.xsd", path);
      EXPECT_TRUE(checked.valid) << Where(block) << ": " << checked.output;
    } else {
      ADD_FAILURE() << Where(block) << ": <" << root
                    << "> is no diagram, study or model: mark it as a fragment";
    }
  }

  // A run writes DIR/<diagram name>/: an example named as a shipped diagram would overwrite that
  // diagram's results.
  void ExpectOwnOutputFolder(const DocBlock& block, const std::string& name) {
    for (const fs::directory_entry& entry :
         fs::recursive_directory_iterator(test_support::SourceDir() + "/diagrams")) {
      if (entry.path().extension() != ".xml") continue;
      pugi::xml_document shipped;
      shipped.load_file(entry.path().c_str());
      const pugi::xml_attribute shipped_name = shipped.document_element().attribute("name");
      EXPECT_NE(shipped_name ? shipped_name.value() : entry.path().stem().string(), name)
          << Where(block) << ": the example writes into the results of " << entry.path();
    }
  }

  void CheckJson(const DocBlock& block) {
    // An excerpt leaves lines out; its file is checked by the command that wrote it.
    if (block.marker.kind == MarkerKind::kFragment || block.marker.kind == MarkerKind::kExcerptOf) {
      return;
    }
    EXPECT_TRUE(nlohmann::json::accept(block.text)) << Where(block) << ": not valid JSON";
  }

  const test_support::ScratchDir& scratch_;
  std::string tree_;
  ShellRun last_;
};

class DocTest : public testing::TestWithParam<std::string> {};

TEST_P(DocTest, EveryBlockRunsAsShown) {
  const test_support::ScratchDir scratch;
  DocReader reader(scratch);
  for (const DocBlock& block : BlocksOf(GetParam())) reader.Check(block);
}

INSTANTIATE_TEST_SUITE_P(Docs, DocTest, testing::ValuesIn(kDocs),
                         [](const testing::TestParamInfo<std::string>& info) {
                           return std::regex_replace(info.param, std::regex("[^A-Za-z0-9]"), "_");
                         });

TEST(DocsAreListed, TheReadmeSaysHowToPutTheProgramsOnPath) {
  bool said = false;
  for (const DocBlock& block : BlocksOf("README.md")) {
    said = said || (block.language == "sh" && block.text.find(kPathLine) != std::string::npos);
  }
  EXPECT_TRUE(said) << "README.md has no shell block with " << kPathLine;
}

TEST(DocsAreListed, EveryMarkdownFileIsFollowed) {
  std::set<std::string> found = {"README.md"};
  for (const fs::directory_entry& entry :
       fs::directory_iterator(test_support::SourceDir() + "/docs")) {
    if (entry.path().extension() == ".md") found.insert("docs/" + entry.path().filename().string());
  }
  EXPECT_EQ(found, std::set<std::string>(kDocs.begin(), kDocs.end()));
}

// Not vacuous: the docs hold many blocks, and most commands are run.
TEST(DocsAreListed, TheDocsHoldRunnableBlocks) {
  int shell = 0, run = 0, xml = 0;
  for (const std::string& doc : kDocs) {
    for (const DocBlock& block : BlocksOf(doc)) {
      if (block.language == "sh") {
        ++shell;
        if (block.marker.kind != MarkerKind::kNotRun) ++run;
      }
      if (block.language == "xml" && block.marker.kind != MarkerKind::kIllustrative) ++xml;
    }
  }
  EXPECT_GE(shell, 20);
  EXPECT_GE(run, 10);
  EXPECT_GE(xml, 15);
}

}  // namespace
}  // namespace blocksim::docs_test
