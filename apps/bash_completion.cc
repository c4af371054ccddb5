#include "apps/bash_completion.h"

namespace blocksim {
namespace {

std::string Words(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "" : " ") + word;
  return text;
}

// Every option name of `command`, long and short, with their dashes.
std::vector<std::string> OptionNames(const CLI::App& command) {
  std::vector<std::string> names;
  for (const CLI::Option* option : command.get_options()) {
    for (const std::string& name : option->get_lnames()) names.push_back("--" + name);
    for (const std::string& name : option->get_snames()) names.push_back("-" + name);
  }
  return names;
}

}  // namespace

std::string BashCompletion(const CLI::App& app, const std::vector<std::string>& solvers) {
  std::vector<std::string> commands;
  std::string cases;
  for (const CLI::App* command : app.get_subcommands({})) {
    commands.push_back(command->get_name());
    cases +=
        "    " + command->get_name() + ") options=\"" + Words(OptionNames(*command)) + "\" ;;\n";
  }
  // The command is the first word after `blocksim` that is not an option.
  return "# bash completion for blocksim: source <(blocksim completion bash)\n"
         "_blocksim() {\n"
         "  local cur=${COMP_WORDS[COMP_CWORD]} prev=${COMP_WORDS[COMP_CWORD-1]}\n"
         "  local command= options= i\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    if [[ ${COMP_WORDS[i]} != -* ]]; then command=${COMP_WORDS[i]}; break; fi\n"
         "  done\n"
         "  if [[ -z $command ]]; then\n"
         "    COMPREPLY=($(compgen -W \"" +
         Words(commands) + " " + Words(OptionNames(app)) +
         "\" -- \"$cur\"))\n"
         "    return\n"
         "  fi\n"
         "  if [[ $prev == --solver ]]; then\n"
         "    COMPREPLY=($(compgen -W \"" +
         Words(solvers) +
         "\" -- \"$cur\"))\n"
         "    return\n"
         "  fi\n"
         "  case $command in\n" +
         cases +
         "  esac\n"
         "  if [[ $cur == -* ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -f -- \"$cur\"))\n"
         "  fi\n"
         "}\n"
         "complete -o filenames -F _blocksim blocksim\n";
}

}  // namespace blocksim
