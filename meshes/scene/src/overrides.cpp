#include "overrides.hpp"

#include "json_file.hpp"

#include <optional>
#include <vector>

namespace ressort::scene::detail {

namespace {

/// The RFC 6901 reference tokens of `pointer` ("/a/b~1c" -> {"a", "b/c"}), or nothing if it is
/// not a pointer: it must start with '/' and '~' must be followed by '0' or '1'.
std::optional<std::vector<std::string>> split_pointer(std::string_view pointer) {
  if (pointer.empty() || pointer.front() != '/') return std::nullopt;
  std::vector<std::string> tokens(1);
  for (std::size_t k = 1; k < pointer.size(); ++k) {
    const char c = pointer[k];
    if (c == '/') {
      tokens.emplace_back();
    } else if (c == '~') {
      if (k + 1 == pointer.size() || (pointer[k + 1] != '0' && pointer[k + 1] != '1')) {
        return std::nullopt;
      }
      tokens.back() += pointer[++k] == '0' ? '~' : '/';
    } else {
      tokens.back() += c;
    }
  }
  return tokens;
}

/// The array index spelled by `token` (RFC 6901: digits, no leading zero), or nothing.
std::optional<std::size_t> array_index(const std::string& token) {
  if (token.empty() || token.size() > 9 || (token.size() > 1 && token.front() == '0')) {
    return std::nullopt;
  }
  for (const char c : token) {
    if (c < '0' || c > '9') return std::nullopt;
  }
  return std::stoul(token);
}

/// VALUE as JSON if it parses (numbers, true, [1,2], "quoted"), otherwise as the string itself,
/// so `--set /integrator=rk4` needs no shell-quoted JSON quotes.
Json parse_value(const std::string& text, std::string_view file, const std::string& where) {
  // Named without the value, which may be 100 KB long.
  check_json_depth(text, std::string(file) + ": --set value");
  try {
    return Json::parse(text);
  } catch (const Json::parse_error&) {
    return Json(text);
  } catch (const Json::exception&) {
    const Json got = text;
    fail(file, where, "number out of range", &got,
         "numbers must be finite, with magnitude below 1.8e308");
  }
}

void apply_override(Json& doc, const std::string& text, std::string_view file) {
  const std::string where = "--set " + text;
  const std::size_t equals = text.find('=');
  if (equals == std::string::npos) {
    fail(file, where, "missing '='", nullptr, "write --set POINTER=VALUE, e.g. --set /dt=1e-4");
  }
  const std::string pointer = text.substr(0, equals);
  const auto tokens = split_pointer(pointer);
  if (!tokens) {
    const Json got = pointer;
    fail(file, where, "not a JSON pointer", &got,
         "a pointer starts with '/', e.g. /springs/0/stiffness; write ~1 for '/' and ~0 for '~'");
  }
  Json value = parse_value(text.substr(equals + 1), file, where);

  // Walk to the parent of the target, creating missing objects on the way.
  Json* node = &doc;
  std::string walked;  // the pointer of *node, for messages
  const auto walked_name = [&] { return walked.empty() ? std::string("the document") : walked; };
  for (std::size_t k = 0; k < tokens->size(); ++k) {
    const std::string& token = (*tokens)[k];
    const bool last = k + 1 == tokens->size();
    if (node->is_object()) {
      Json& next = (*node)[token];
      if (last) {
        next = std::move(value);
        return;
      }
      if (next.is_null()) next = Json::object();
      node = &next;
    } else if (node->is_array()) {
      const auto index =
          token == "-" ? std::optional<std::size_t>(node->size()) : array_index(token);
      const bool append = last && index && *index == node->size();
      if (!index || (*index >= node->size() && !append)) {
        fail(file, where, walked_name() + " has no element " + token, nullptr,
             "it has " + std::to_string(node->size()) +
                 " element(s), numbered from 0; the index - appends one");
      }
      if (append) {
        node->push_back(std::move(value));
        return;
      }
      if (last) {
        (*node)[*index] = std::move(value);
        return;
      }
      node = &(*node)[*index];
    } else {
      fail(file, where, walked_name() + " is not an object or an array", node,
           "--set can only set a member of an object or an element of an array");
    }
    walked.append("/").append(escape_pointer_token(token));
  }
}

}  // namespace

void apply_overrides(Json& doc, std::span<const std::string> overrides, std::string_view file) {
  for (const std::string& text : overrides) apply_override(doc, text, file);
}

}  // namespace ressort::scene::detail
