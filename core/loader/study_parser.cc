#include "core/loader/study_parser.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <string_view>

#include "core/base/join_names.h"
#include "core/base/numbers.h"
#include "core/loader/element_rules.h"
#include "core/loader/output_names.h"
#include "core/loader/xml_tree.h"
#include "core/study/grid_values.h"

namespace blocksim {
namespace {

std::vector<std::string> Words(std::string_view text) {
  std::vector<std::string> words;
  constexpr std::string_view kBlanks = " \t\r\n";
  for (std::size_t start = text.find_first_not_of(kBlanks); start != std::string_view::npos;) {
    const std::size_t end = std::min(text.find_first_of(kBlanks, start), text.size());
    words.emplace_back(text.substr(start, end - start));
    start = text.find_first_not_of(kBlanks, end);
  }
  return words;
}

// "'cross', 'zip'".
template <class Names>
std::string Quoted(const Names& names) {
  return JoinNames(names, [](std::string_view name) { return "'" + std::string(name) + "'"; });
}

// The numbers of a blank-separated list. `form` ("mean std") names them for the message and
// fixes their count; an empty form takes one or more.
std::vector<double> Numbers(const XmlElement& element, std::string_view attribute,
                            const std::string& text, std::string_view form) {
  const std::vector<std::string> words = Words(text);
  std::vector<double> numbers;
  for (const std::string& word : words) {
    const std::optional<double> number = ParseNumber(word);
    if (!number || !std::isfinite(*number)) break;
    numbers.push_back(*number);
  }
  const bool counted = form.empty() ? !words.empty() : words.size() == Words(form).size();
  if (!counted || numbers.size() != words.size()) {
    throw Error(element.origin, DescribeAttribute(element, attribute) + " must be " +
                                    (form.empty() ? "one or more numbers separated by blanks"
                                                  : "the numbers '" + std::string(form) + "'") +
                                    ", got '" + text + "'");
  }
  return numbers;
}

// The one attribute of `names` that `element` has; throws for none and for several.
std::string_view OneOf(const XmlElement& element, const std::string& name,
                       std::initializer_list<std::string_view> names) {
  std::vector<std::string_view> given;
  for (std::string_view attribute : names) {
    if (element.Find(attribute)) given.push_back(attribute);
  }
  if (given.size() != 1) {
    throw Error(element.origin, "<" + element.name + "> '" + name + "' needs exactly one of " +
                                    Quoted(names) +
                                    (given.empty() ? "" : ", got " + Quoted(given)));
  }
  return given.front();
}

// The index in `options` of the attribute's value, or 0 (the default) when it is absent.
int Choice(const XmlElement& element, std::string_view attribute,
           std::initializer_list<std::string_view> options) {
  const std::string* text = element.Find(attribute);
  if (!text) return 0;
  for (auto option = options.begin(); option != options.end(); ++option) {
    if (*text == *option) return static_cast<int>(option - options.begin());
  }
  throw Error(element.origin, DescribeAttribute(element, attribute) + " must be one of " +
                                  Quoted(options) + ", got '" + *text + "'");
}

std::vector<double> ParseAxis(const XmlElement& element, std::string_view attribute,
                              const std::string& text) {
  const std::vector<double> numbers = Numbers(element, attribute, text, "start stop count");
  const double count = numbers[2];
  if (std::floor(count) != count || count < 0 || count >= 2147483648.0) {
    throw Error(element.origin, DescribeAttribute(element, attribute) +
                                    " needs a whole count as its third number, got '" + text + "'");
  }
  const bool log = attribute == "logspace";
  const auto problem = log ? CheckLogspace(numbers[0], numbers[1], static_cast<int>(count))
                           : CheckLinspace(numbers[0], numbers[1], static_cast<int>(count));
  if (problem) throw Error(element.origin, DescribeAttribute(element, attribute) + " " + *problem);
  return log ? Logspace(numbers[0], numbers[1], static_cast<int>(count))
             : Linspace(numbers[0], numbers[1], static_cast<int>(count));
}

GridParameter ParseGridParameter(const XmlElement& element) {
  CheckAttributes(element, {"name", "values", "linspace", "logspace"});
  CheckChildren(element, {});
  GridParameter parameter{RequiredAttribute(element, "name"), {}};
  const std::string_view given = OneOf(element, parameter.name, {"values", "linspace", "logspace"});
  const std::string& text = *element.Find(given);
  parameter.values =
      given == "values" ? Numbers(element, given, text, "") : ParseAxis(element, given, text);
  return parameter;
}

Grid ParseGrid(const XmlElement& element, StudySpec& spec) {
  CheckAttributes(element, {"combine"});
  CheckChildren(element, {{"parameter", true}});
  Grid grid;
  grid.combine =
      Choice(element, "combine", {"cross", "zip"}) == 0 ? GridCombine::kCross : GridCombine::kZip;
  spec.grids.push_back(element.origin);
  spec.grid_parameters.emplace_back();
  for (const XmlElement& child : element.children) {
    grid.parameters.push_back(ParseGridParameter(child));
    spec.grid_parameters.back().push_back(child.origin);
  }
  return grid;
}

SampledParameter ParseSampledParameter(const XmlElement& element) {
  CheckAttributes(element, {"name", "uniform", "normal", "lognormal", "truncate"});
  CheckChildren(element, {});
  SampledParameter parameter{RequiredAttribute(element, "name"), {}};
  const std::string_view kind = OneOf(element, parameter.name, {"uniform", "normal", "lognormal"});
  std::optional<Interval> truncate;
  if (const std::string* text = element.Find("truncate")) {
    if (kind == "uniform") {
      throw Error(element.origin, DescribeAttribute(element, "truncate") +
                                      " applies to normal and lognormal only: a truncated "
                                      "uniform is a uniform over the narrower range");
    }
    const std::vector<double> bounds = Numbers(element, "truncate", *text, "low high");
    truncate = Interval{bounds[0], bounds[1]};
  }
  const std::string& text = *element.Find(kind);
  if (kind == "uniform") {
    const std::vector<double> v = Numbers(element, kind, text, "low high");
    parameter.distribution = UniformDistribution{v[0], v[1]};
  } else if (kind == "normal") {
    const std::vector<double> v = Numbers(element, kind, text, "mean std");
    parameter.distribution = NormalDistribution{v[0], v[1], truncate};
  } else {
    const std::vector<double> v = Numbers(element, kind, text, "mu sigma");
    parameter.distribution = LogNormalDistribution{v[0], v[1], truncate};
  }
  return parameter;
}

Samples ParseSamples(const XmlElement& element, StudySpec& spec) {
  CheckAttributes(element, {"count", "method"});
  CheckChildren(element, {{"parameter", true}});
  Samples samples;
  samples.count = PlainInteger(element, "count", RequiredAttribute(element, "count"), 1);
  samples.method = Choice(element, "method", {"random", "latin-hypercube"}) == 0
                       ? SampleMethod::kRandom
                       : SampleMethod::kLatinHypercube;
  spec.samples = element.origin;
  for (const XmlElement& child : element.children) {
    samples.parameters.push_back(ParseSampledParameter(child));
    spec.sample_parameters.push_back(child.origin);
  }
  return samples;
}

Seeds ParseSeeds(const XmlElement& element, StudySpec& spec) {
  CheckAttributes(element, {"count"});
  CheckChildren(element, {{"parameter", true}});
  Seeds seeds;
  seeds.count = PlainInteger(element, "count", RequiredAttribute(element, "count"), 1);
  spec.seeds = element.origin;
  for (const XmlElement& child : element.children) {
    CheckAttributes(child, {"name"});
    CheckChildren(child, {});
    seeds.parameters.push_back(RequiredAttribute(child, "name"));
    spec.seed_parameters.push_back(child.origin);
  }
  return seeds;
}

Keep ParseKeep(const XmlElement& element) {
  CheckAttributes(element, {"signals", "decimate"});
  CheckChildren(element, {});
  Keep keep;
  if (const std::string* signals = element.Find("signals")) {
    keep.signals = Words(*signals);
    if (keep.signals.empty()) {
      throw Error(element.origin, DescribeAttribute(element, "signals") +
                                      " lists no signals (leave it out to keep none)");
    }
  }
  if (const std::string* decimate = element.Find("decimate")) {
    if (keep.signals.empty()) {
      throw Error(element.origin, DescribeAttribute(element, "decimate") +
                                      " thins the kept signals, but <keep> keeps none: add "
                                      "attribute 'signals'");
    }
    keep.decimate = PlainInteger(element, "decimate", *decimate, 1);
  }
  return keep;
}

// The diagram's path, relative to the study file's folder; it must be a file.
std::string DiagramPath(const XmlElement& root, const std::string& study_path) {
  const std::string& diagram = RequiredAttribute(root, "diagram");
  const std::filesystem::path path =
      (std::filesystem::path(study_path).parent_path() / diagram).lexically_normal();
  std::error_code error;
  if (diagram.empty() || !std::filesystem::is_regular_file(path, error)) {
    throw Error(root.origin, DescribeAttribute(root, "diagram") + ": there is no file '" + diagram +
                                 "' (looked for '" + path.string() +
                                 "': the path is relative to the study file's folder)");
  }
  return path.string();
}

Error ProblemError(const StudySpec& spec, const StudyProblem& problem) {
  const StudyPlace& place = problem.place;
  const std::string element =
      place.parameter < 0 ? std::string(SectionName(place.section)) : "parameter";
  const std::string& field = problem.problem.field;
  std::string message = field.empty() ? "<" + element + ">" : DescribeAttribute(element, field);
  if (place.parameter >= 0) message += " '" + ParameterName(spec.definition, place) + "'";
  message += " " + problem.problem.message;
  if (problem.earlier) message += " (first at " + spec.OriginOf(*problem.earlier).where + ")";
  return Error(spec.OriginOf(place), message);
}

}  // namespace

StudySpec ParseStudy(const XmlSource& source) {
  const XmlElement root = ParseXml(source);
  if (root.name != "study") {
    throw Error(root.origin, "the root element must be <study>, got <" + root.name + ">");
  }
  CheckAttributes(root, {"name", "diagram", "seed"});
  CheckChildren(root, {{"grid", true}, {"samples"}, {"seeds"}, {"keep"}});
  StudySpec spec;
  spec.path = source.path();
  spec.origin = root.origin;
  StudyDefinition& study = spec.definition;
  const std::string* name = root.Find("name");
  study.name = name ? *name : std::filesystem::path(source.path()).stem().string();
  // A study's name is the folder its sweep writes into.
  ThrowIfProblem(root, "name", study.name, FileNameProblem(study.name));
  study.diagram = DiagramPath(root, source.path());
  if (const std::string* seed = root.Find("seed")) study.seed = PlainSeed(root, "seed", *seed);
  for (const XmlElement& child : root.children) {
    if (child.name == "grid") {
      study.grids.push_back(ParseGrid(child, spec));
    } else if (child.name == "samples") {
      study.samples = ParseSamples(child, spec);
    } else if (child.name == "seeds") {
      study.seeds = ParseSeeds(child, spec);
    } else {
      study.keep = ParseKeep(child);
      spec.keep = child.origin;
    }
  }
  if (const std::optional<StudyProblem> problem = FindStudyProblem(study)) {
    throw ProblemError(spec, *problem);
  }
  return spec;
}

}  // namespace blocksim
