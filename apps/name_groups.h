#pragma once
// Groups names that differ in one '_'-separated word, so that one figure compares the
// controllers: itae_nleso and itae_leso are the lines "nleso" and "leso" of the group
// "itae_*"; itae_nleso_perturbed and itae_leso_perturbed those of "itae_*_perturbed";
// isu_unlimited_nleso and isu_unlimited_leso those of "isu_unlimited_*".
//
// The rule: a name's pattern is the name with one of its words replaced by '*', the word at
// the position where the most of the given names (itself included) fit the pattern; a tie goes
// to the later position. So the controller word wins over the index kind, which names like
// itae_nleso and isu_nleso would otherwise also share ("*_nleso"). The names that chose the same
// pattern are one group; a name that shares its pattern with no other stands alone.

#include <string>
#include <vector>

namespace blocksim {

struct NameGroup {
  // The pattern ("itae_*_perturbed"); a name alone: the name itself.
  std::string pattern{};
  std::vector<std::string> names{};   // in the order given
  std::vector<std::string> labels{};  // each name's replaced word; a name alone: the name
  // The pattern's words other than '*', joined by `separator`: "itae perturbed" with " ".
  std::string Words(const std::string& separator) const;
};

// The groups in the order of their first name.
std::vector<NameGroup> GroupNames(const std::vector<std::string>& names);

}  // namespace blocksim
