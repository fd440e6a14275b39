#include "json_node.hpp"

#include <cmath>

#include "ressort/scene/scene_error.hpp"

namespace ressort::scene::detail {

namespace {

/// Longest rendering of an array or object (characters); a whole "particles" list is no help.
constexpr std::size_t max_structured_length = 60;
/// Longest rendering of a string: paths are shown whole, a 100 KB token is not.
constexpr std::size_t max_string_length = 200;

/// A scalar as compact JSON (nan and inf spelled out: JSON cannot, and nlohmann would print
/// null), cut after `limit` characters.
std::string render_scalar(const Json& value, std::size_t limit) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    const double d = value.get<double>();
    return std::isnan(d) ? "nan" : (d > 0 ? "inf" : "-inf");
  }
  // Compact dump escapes control characters, so the message stays on one line.
  std::string text = value.dump(-1, ' ', false, Json::error_handler_t::replace);
  if (text.size() > limit) {
    text = text.substr(0, limit) + "... (" + std::to_string(text.size()) + " characters)";
  }
  return text;
}

/// Appends `value` to `out` as compact JSON until `out` passes `limit` characters. Each level
/// writes a bracket first, so the recursion is never deeper than `limit`, however deep the
/// value nests.
void render_into(const Json& value, std::string& out, std::size_t limit) {
  if (out.size() > limit) return;
  if (!value.is_structured()) {
    out += render_scalar(value, limit);
    return;
  }
  out += value.is_array() ? '[' : '{';
  bool first = true;
  for (auto it = value.begin(); it != value.end() && out.size() <= limit; ++it) {
    if (!first) out += ',';
    first = false;
    if (value.is_object()) out += render_scalar(Json(it.key()), limit) + ":";
    render_into(*it, out, limit);
  }
  out += value.is_array() ? ']' : '}';
}

}  // namespace

std::string render(const Json& value) {
  if (!value.is_structured()) return render_scalar(value, max_string_length);
  std::string text;
  render_into(value, text, max_structured_length);
  if (text.size() > max_structured_length) text = text.substr(0, max_structured_length - 3) + "...";
  return text;
}

void fail(std::string_view file, std::string_view where, std::string_view problem, const Json* got,
          std::string_view fix) {
  std::string message(file);
  // A pointer through a 100 KB key is quoted in part.
  if (where.size() > max_string_length) {
    message.append(": ").append(where.substr(0, max_string_length));
    message.append("... (" + std::to_string(where.size()) + " characters)");
  } else if (!where.empty()) {
    message.append(": ").append(where);
  }
  message.append(": ").append(problem);
  if (got != nullptr) message.append(", got ").append(render(*got));
  if (!fix.empty()) message.append(" (").append(fix).append(")");
  throw SceneError(message);
}

std::string escape_pointer_token(std::string_view token) {
  std::string out;
  for (const char c : token) {
    if (c == '~') {
      out += "~0";
    } else if (c == '/') {
      out += "~1";
    } else {
      out += c;
    }
  }
  return out;
}

void JsonNode::fail(std::string_view problem, std::string_view fix) const {
  detail::fail(file_, pointer_, problem, value_, fix);
}

JsonNode JsonNode::child(const Json& value, std::string_view token) const {
  return JsonNode(value, pointer_ + "/" + escape_pointer_token(token), file_);
}

void JsonNode::expect_object(std::initializer_list<std::string_view> allowed,
                             std::string_view fix) const {
  if (!value_->is_object()) fail("must be an object", fix);
  for (const auto& [key, value] : value_->items()) {
    bool known = false;
    for (const std::string_view name : allowed) known = known || key == name;
    if (!known) {
      std::string list;
      for (const std::string_view name : allowed)
        list += (list.empty() ? "" : ", ") + std::string(name);
      child(value, key).fail("unknown key", "allowed keys: " + list);
    }
  }
}

JsonNode JsonNode::member(std::string_view key, std::string_view fix) const {
  const auto it = value_->find(key);
  if (it == value_->end()) {
    // There is no value to show: the message names the missing key by its pointer.
    detail::fail(file_, pointer_ + "/" + escape_pointer_token(key), "required key is missing",
                 nullptr, fix);
  }
  return child(*it, key);
}

std::optional<JsonNode> JsonNode::optional_member(std::string_view key) const {
  const auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return child(*it, key);
}

std::size_t JsonNode::expect_array(std::string_view fix, std::size_t min_size) const {
  if (!value_->is_array()) fail("must be an array", fix);
  if (value_->size() < min_size)
    fail("must have at least " + std::to_string(min_size) + " element(s)", fix);
  return value_->size();
}

JsonNode JsonNode::element(std::size_t i) const { return child((*value_)[i], std::to_string(i)); }

double JsonNode::number(std::string_view fix) const {
  if (!value_->is_number()) fail("must be a number", fix);
  const double d = value_->get<double>();
  if (!std::isfinite(d)) fail("must be a finite number", fix);
  return d;
}

double JsonNode::positive(std::string_view fix) const {
  const double d = number(fix);
  if (!(d > 0)) fail("must be > 0", fix);
  return d;
}

double JsonNode::non_negative(std::string_view fix) const {
  const double d = number(fix);
  if (!(d >= 0)) fail("must be >= 0", fix);
  return d;
}

std::int64_t JsonNode::integer(std::int64_t min, std::int64_t max, std::string_view fix) const {
  // JSON Schema counts 2.0 as an integer; accept it too so the schema and the loader agree.
  const double d = number(fix);
  if (d != std::floor(d)) fail("must be an integer", fix);
  if (d < static_cast<double>(min) || d > static_cast<double>(max)) {
    fail("must be an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]", fix);
  }
  return value_->is_number_float() ? static_cast<std::int64_t>(d) : value_->get<std::int64_t>();
}

int JsonNode::particle_index(int count, std::string_view fix) const {
  const double d = number(fix);
  if (d != std::floor(d)) fail("must be an integer particle index", fix);
  if (d < 0 || d >= count) {
    fail("particle index out of range", "the scene has " + std::to_string(count) +
                                            " particle(s), numbered 0 to " +
                                            std::to_string(count - 1));
  }
  return static_cast<int>(d);
}

bool JsonNode::boolean(std::string_view fix) const {
  if (!value_->is_boolean()) fail("must be true or false", fix);
  return value_->get<bool>();
}

std::string JsonNode::string(std::string_view fix) const {
  if (!value_->is_string()) fail("must be a string", fix);
  return value_->get<std::string>();
}

Eigen::Vector3d JsonNode::vector3(std::string_view fix) const {
  if (!value_->is_array() || value_->size() != 3)
    fail("must be an array of 3 numbers [x, y, z]", fix);
  Eigen::Vector3d v;
  for (std::size_t k = 0; k < 3; ++k) v[static_cast<Eigen::Index>(k)] = element(k).number(fix);
  return v;
}

}  // namespace ressort::scene::detail
