#include "renderer.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ressort::playground {
namespace {

constexpr const char* vertex_shader = R"(#version 330 core
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
uniform mat4 view_projection;
uniform vec3 offset;
out vec3 world_position;
out vec3 world_normal;
void main() {
  world_position = position + offset;
  world_normal = normal;
  gl_Position = view_projection * vec4(world_position, 1.0);
  gl_PointSize = 4.0;  // particles of a network without a surface
}
)";

// Two-sided lighting: a cloth's back faces turn their normal towards the viewer (and get their
// own colour), so both sides are lit. The key light rides with the camera, up and to the left,
// so whatever the view the side facing the camera is lit; a fill from below keeps the far side
// of a fold readable. A surface with a zero normal (a degenerate vertex) is drawn by its
// ambient term alone, never as NaN.
constexpr const char* fragment_shader = R"(#version 330 core
in vec3 world_position;
in vec3 world_normal;
uniform vec3 eye;
uniform vec3 front_colour;
uniform vec3 back_colour;
uniform int two_sided;
uniform float checker;
uniform int flat_colour;
out vec4 colour;
void main() {
  if (flat_colour != 0) { colour = vec4(front_colour, 1.0); return; }
  vec3 view = normalize(eye - world_position);
  float len = length(world_normal);
  vec3 n = len > 0.0 ? world_normal / len : vec3(0.0);
  vec3 base = front_colour;
  if (two_sided != 0 && !gl_FrontFacing) { n = -n; base = back_colour; }
  if (two_sided == 0 && dot(n, view) < 0.0) n = -n;
  if (checker > 0.0) {
    vec3 cell = floor(world_position / checker);
    base *= mod(cell.x + cell.y + cell.z, 2.0) < 0.5 ? 1.0 : 0.8;
  }
  vec3 up = vec3(0.0, 1.0, 0.0);
  vec3 right = normalize(cross(-view, up) + vec3(1e-6, 0.0, 0.0));
  vec3 key = normalize(view + 0.6 * up - 0.4 * right);
  float diffuse = max(dot(n, key), 0.0);
  float fill = 0.25 * max(dot(n, -up), 0.0);
  float specular = pow(max(dot(n, normalize(key + view)), 0.0), 48.0) * 0.25;
  vec3 lit = base * (0.3 + 0.7 * diffuse + fill) + vec3(specular);
  colour = vec4(lit, 1.0);
}
)";

/// Throws with the GL's log if a shader did not compile or a program did not link: `get` and
/// `get_log` are glGetShaderiv / glGetShaderInfoLog or their program twins.
template <class Get, class GetLog>
void check(GLuint object, GLenum status, Get get, GetLog get_log, const char* what) {
  GLint ok = 0;
  get(object, status, &ok);
  if (ok) return;
  char log[2048];
  get_log(object, static_cast<GLsizei>(sizeof log), nullptr, log);
  throw std::runtime_error(std::string(what) + ": " + log);
}

GLuint compile(GLenum kind, const char* source) {
  const GLuint shader = glCreateShader(kind);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  check(shader, GL_COMPILE_STATUS, glGetShaderiv, glGetShaderInfoLog, "shader does not compile");
  return shader;
}

/// A VAO with position and normal buffers (attributes 0 and 1) and, if given, an index buffer.
void make_buffers(GLuint& vao, GLuint& positions, GLuint& normals) {
  glGenVertexArrays(1, &vao);
  glBindVertexArray(vao);
  glGenBuffers(1, &positions);
  glBindBuffer(GL_ARRAY_BUFFER, positions);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glGenBuffers(1, &normals);
  glBindBuffer(GL_ARRAY_BUFFER, normals);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
}

void upload(GLuint buffer, const std::vector<float>& data, GLenum usage) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.size() * sizeof(float)), data.data(),
               usage);
}

}  // namespace

Renderer::Renderer() {
  const GLuint vs = compile(GL_VERTEX_SHADER, vertex_shader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, fragment_shader);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  check(program_, GL_LINK_STATUS, glGetProgramiv, glGetProgramInfoLog, "shaders do not link");
  u_view_projection_ = glGetUniformLocation(program_, "view_projection");
  u_offset_ = glGetUniformLocation(program_, "offset");
  u_eye_ = glGetUniformLocation(program_, "eye");
  u_front_ = glGetUniformLocation(program_, "front_colour");
  u_back_ = glGetUniformLocation(program_, "back_colour");
  u_two_sided_ = glGetUniformLocation(program_, "two_sided");
  u_checker_ = glGetUniformLocation(program_, "checker");
  u_flat_ = glGetUniformLocation(program_, "flat_colour");
  make_buffers(line_.vao, line_.positions, line_.normals);
}

Renderer::~Renderer() {
  for (Buffers& b : body_buffers_) release(b);
  for (ColliderBuffers& c : colliders_) release(c.buffers);
  release(line_);
  glDeleteProgram(program_);
}

void Renderer::release(Buffers& b) {
  glDeleteBuffers(1, &b.positions);
  glDeleteBuffers(1, &b.normals);
  if (b.indices != 0) glDeleteBuffers(1, &b.indices);
  glDeleteVertexArrays(1, &b.vao);
  b = Buffers{};
}

void Renderer::set_colliders(const scene::Scene& scene, const Eigen::AlignedBox3d& bounds) {
  set_colliders(scene.model.colliders, bounds);
}

void Renderer::set_colliders(const std::vector<Collider>& colliders,
                             const Eigen::AlignedBox3d& bounds) {
  for (ColliderBuffers& c : colliders_) release(c.buffers);
  colliders_.clear();
  for (const Collider& collider : colliders) {
    const TriangleMesh mesh = collider_mesh(collider, bounds);
    ColliderBuffers c;
    make_buffers(c.buffers.vao, c.buffers.positions, c.buffers.normals);
    upload(c.buffers.positions, mesh.positions, GL_STATIC_DRAW);
    upload(c.buffers.normals, mesh.normals, GL_STATIC_DRAW);
    c.buffers.vertices = mesh.vertex_count();
    c.velocity = collider.velocity;
    colliders_.push_back(c);
  }
}

void Renderer::sync_bodies(const World& world) {
  const std::vector<BodyId> bodies = world.bodies();
  if (bodies == bodies_) return;
  for (Buffers& b : body_buffers_) release(b);
  body_buffers_.clear();
  positions_.clear();
  normals_.clear();
  bodies_ = bodies;
  for (BodyId body : bodies_) {
    Buffers b;
    make_buffers(b.vao, b.positions, b.normals);
    const auto& triangles = world.triangles(body);
    std::vector<GLuint> indices;
    // A network without a surface (a scene that lists its particles) is drawn as its springs
    // and particles instead.
    b.network = triangles.empty();
    if (b.network) {
      for (const Spring& spring : world.model(body).springs) {
        indices.push_back(static_cast<GLuint>(spring.i));
        indices.push_back(static_cast<GLuint>(spring.j));
      }
    }
    for (const auto& t : triangles) {
      for (int corner : t) indices.push_back(static_cast<GLuint>(corner));
    }
    glGenBuffers(1, &b.indices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.indices);  // recorded in the bound VAO
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(indices.size() * sizeof(GLuint)),
                 indices.data(), GL_STATIC_DRAW);
    b.vertices = b.network ? world.model(body).size() : world.surface_vertex_count(body);
    b.index_count = static_cast<int>(indices.size());
    body_buffers_.push_back(b);
    positions_.emplace_back(static_cast<std::size_t>(3 * b.vertices));
    normals_.emplace_back(b.network ? 0 : static_cast<std::size_t>(3 * b.vertices));
  }
}

void Renderer::draw(const World& world, const Eigen::Matrix4f& view_projection,
                    const Eigen::Vector3d& eye, int width, int height,
                    const std::optional<Eigen::Vector3d>& grab_target) {
  capture(world, grab_target);
  render(view_projection, eye, width, height);
}

void Renderer::capture(const World& world, const std::optional<Eigen::Vector3d>& grab_target) {
  sync_bodies(world);
  time_ = world.time();
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    std::vector<float>& positions = positions_[k];
    if (body_buffers_[k].network) {
      const Eigen::Matrix3Xd& x = world.state(bodies_[k]).x;
      for (Eigen::Index i = 0; i < x.cols(); ++i) {
        for (int c = 0; c < 3; ++c) {
          positions[static_cast<std::size_t>(3 * i + c)] = static_cast<float>(x(c, i));
        }
      }
      continue;
    }
    // Interpolated between the last two steps (engine/README.md §12), so a frame that is not a
    // whole number of steps does not judder.
    world.surface_positions(bodies_[k], positions, true);
    world.surface_normals(bodies_[k], normals_[k], true);
  }
  // The grab spring: a line from the grabbed surface point to the mouse's target.
  grab_line_.clear();
  if (const std::optional<SurfaceHit> hit = world.grabbed(); hit && grab_target) {
    const auto it = std::find(bodies_.begin(), bodies_.end(), hit->body);
    if (it != bodies_.end()) {
      const std::vector<float>& p = positions_[static_cast<std::size_t>(it - bodies_.begin())];
      const auto& tri = world.triangles(hit->body)[static_cast<std::size_t>(hit->triangle)];
      Eigen::Vector3d point = Eigen::Vector3d::Zero();
      for (int c = 0; c < 3; ++c) {
        const std::size_t v = 3 * static_cast<std::size_t>(tri[static_cast<std::size_t>(c)]);
        point += hit->barycentric[c] * Eigen::Vector3d(p[v], p[v + 1], p[v + 2]);
      }
      grab_line_ = {static_cast<float>(point.x()),        static_cast<float>(point.y()),
                    static_cast<float>(point.z()),        static_cast<float>(grab_target->x()),
                    static_cast<float>(grab_target->y()), static_cast<float>(grab_target->z())};
    }
  }
}

void Renderer::render(const Eigen::Matrix4f& view_projection, const Eigen::Vector3d& eye, int width,
                      int height) {
  glViewport(0, 0, width, height);
  glClearColor(background_rgb[0], background_rgb[1], background_rgb[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // a cloth has two sides to show
  glEnable(GL_PROGRAM_POINT_SIZE);
  glUseProgram(program_);
  glUniformMatrix4fv(u_view_projection_, 1, GL_FALSE, view_projection.data());  // column-major
  glUniform3f(u_eye_, static_cast<float>(eye.x()), static_cast<float>(eye.y()),
              static_cast<float>(eye.z()));
  glUniform1i(u_flat_, 0);

  // Colliders: grey, checkered every 0.25 m so a floor shows depth and motion over it.
  glUniform1i(u_two_sided_, 0);
  glUniform1f(u_checker_, 0.25f);
  for (std::size_t k = 0; k < colliders_.size(); ++k) {
    const ColliderBuffers& c = colliders_[k];
    const std::array<float, 3> grey = {0.55f, 0.57f, 0.6f};
    const std::array<float, 3>& rgb = k < collider_colours_.size() ? collider_colours_[k] : grey;
    glUniform3f(u_front_, rgb[0], rgb[1], rgb[2]);
    const Eigen::Vector3d offset =
        k < collider_offsets_.size() ? collider_offsets_[k] : Eigen::Vector3d(c.velocity * time_);
    glUniform3f(u_offset_, static_cast<float>(offset.x()), static_cast<float>(offset.y()),
                static_cast<float>(offset.z()));
    glBindVertexArray(c.buffers.vao);
    glDrawArrays(GL_TRIANGLES, 0, c.buffers.vertices);
  }

  // Bodies, as captured.
  glUniform3f(u_offset_, 0.0f, 0.0f, 0.0f);
  glUniform1i(u_two_sided_, 1);
  glUniform1f(u_checker_, 0.0f);
  for (std::size_t k = 0; k < bodies_.size(); ++k) {
    const Tint tint =
        k < body_tints_.size() ? body_tints_[k] : Tint{{0.93f, 0.5f, 0.22f}, {0.35f, 0.62f, 0.85f}};
    glUniform3f(u_front_, tint.front[0], tint.front[1], tint.front[2]);
    glUniform3f(u_back_, tint.back[0], tint.back[1], tint.back[2]);
    const Buffers& b = body_buffers_[k];
    glBindVertexArray(b.vao);
    upload(b.positions, positions_[k], GL_STREAM_DRAW);
    if (b.network) {
      glUniform1i(u_flat_, 1);
      glUniform3f(u_front_, 0.8f, 0.82f, 0.86f);
      glDrawElements(GL_LINES, b.index_count, GL_UNSIGNED_INT, nullptr);
      glUniform3f(u_front_, 0.93f, 0.5f, 0.22f);
      glDrawArrays(GL_POINTS, 0, b.vertices);
      glUniform1i(u_flat_, 0);
      continue;
    }
    upload(b.normals, normals_[k], GL_STREAM_DRAW);
    glDrawElements(GL_TRIANGLES, b.index_count, GL_UNSIGNED_INT, nullptr);
  }

  if (!grab_line_.empty()) draw_lines(grab_line_);
  if (!overlay_.empty()) {
    std::vector<float> lines;
    for (const Eigen::Vector3d& p : overlay_) {
      for (int c = 0; c < 3; ++c) lines.push_back(static_cast<float>(p[c]));
    }
    draw_lines(lines);
  }
  glBindVertexArray(0);
}

void Renderer::draw_lines(const std::vector<float>& ends) {
  upload(line_.positions, ends, GL_STREAM_DRAW);
  upload(line_.normals, std::vector<float>(ends.size(), 0.0f), GL_STREAM_DRAW);
  glUniform1i(u_flat_, 1);
  glUniform3f(u_front_, 1.0f, 1.0f, 1.0f);
  glDisable(GL_DEPTH_TEST);
  glBindVertexArray(line_.vao);
  glDrawArrays(GL_LINES, 0, static_cast<GLsizei>(ends.size() / 3));
  glEnable(GL_DEPTH_TEST);
}

}  // namespace ressort::playground
