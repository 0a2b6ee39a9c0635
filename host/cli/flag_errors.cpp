#include "cli/flag_errors.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "core/field_error.h"
#include "model/material.h"

namespace facet::cli {

namespace {

// A field's flag: "--" and the field with '-' for '_' ("alpha_y" → "--alpha-y"), but for these.
std::string flag_of(const std::string& field) {
  static const std::map<std::string, std::string> renamed = {
      {"tolerance", "--tol"}, {"estimator", "--method"}, {"channel override", "--channel"}};
  if (const auto it = renamed.find(field); it != renamed.end()) return it->second;
  std::string flag = "--" + field;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

}  // namespace

const CLI::Option* find_flag(const CLI::App& app, const std::string& flag) {
  const CLI::Option* o = app.get_option_no_throw(flag);
  for (const CLI::App* sub : app.get_subcommands())
    if (!o) o = sub->get_option_no_throw(flag);
  return o;
}

std::string flag_message(const std::exception& e, const CLI::App& app) {
  if (const auto* p = dynamic_cast<const ParameterError*>(&e)) {
    const std::string flag = flag_of(p->field);
    const std::string channel = p->component >= 0 ? fmt::format(" (channel {})", "rgb"[p->component]) : "";
    if (find_flag(app, flag)) return fmt::format("{} {}", flag, p->problem(channel));
  } else if (const auto* c = dynamic_cast<const FieldConflict*>(&e)) {
    const std::string a = flag_of(c->field), b = flag_of(c->other);
    if (find_flag(app, a) && find_flag(app, b)) return fmt::format("{} and {} both given: {}", a, b, c->hint);
  } else if (const auto* f = dynamic_cast<const FieldError*>(&e)) {
    const std::string flag = flag_of(f->field);
    if (find_flag(app, flag)) return fmt::format("{} {}", flag, f->detail);
  }
  return e.what();
}

}  // namespace facet::cli
