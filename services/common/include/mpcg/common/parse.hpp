// Text to values for every front end (flags, YAML, fault specifications):
// one set of rules, and an InputError that names the field.
#pragma once

#include <string>

namespace mpcg {

/// The whole of `text` as a finite number; throws InputError(field) otherwise.
double parse_number(const std::string& field, const std::string& text);
/// A whole number of magnitude <= 1e9.
int parse_integer(const std::string& field, const std::string& text);
/// true/yes/1 or false/no/0.
bool parse_bool(const std::string& field, const std::string& text);

}  // namespace mpcg
