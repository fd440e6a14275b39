#pragma once
/// \file
/// OpenGL 3.3 core drawing of a world: every body's surface with per-vertex normals, lit on both
/// sides (a network without a surface: its springs and particles), the scene's colliders, and
/// the grab spring. Needs a current context (window or EGL);
/// GL functions come from libepoxy.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <utility>
#include <vector>

#include <epoxy/gl.h>

#include "collider_mesh.hpp"
#include "ressort/collider.hpp"
#include "ressort/scene/scene.hpp"
#include "ressort/world.hpp"

namespace ressort::playground {

/// The clear colour, 0–1 (also what the test takes for "no cloth here").
inline constexpr std::array<float, 3> background_rgb = {0.16f, 0.18f, 0.22f};

class Renderer {
 public:
  /// Compiles the shaders; throws std::runtime_error with the GL log if they do not compile.
  Renderer();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// The colliders of `scene` (at their t = 0 poses; moving ones are offset by velocity · t when
  /// drawn), sized for a scene within `bounds`.
  void set_colliders(const scene::Scene& scene, const Eigen::AlignedBox3d& bounds);
  /// The same for colliders a program made itself (the jelly game's course).
  void set_colliders(const std::vector<Collider>& colliders, const Eigen::AlignedBox3d& bounds);
  /// Where each collider is drawn, as a translation of its t = 0 shape (m), in set_colliders'
  /// order: for colliders a program places with World::set_collider_pose. Empty (the default):
  /// velocity · t.
  void set_collider_offsets(std::vector<Eigen::Vector3d> offsets) {
    collider_offsets_ = std::move(offsets);
  }

  /// Colours, 0–1 RGB: a body's two sides, by world.bodies() index, and a collider's, by
  /// set_colliders index; a body or collider without one keeps the default (orange and blue
  /// sides, grey colliders).
  struct Tint {
    std::array<float, 3> front;
    std::array<float, 3> back;
  };
  void set_body_tints(std::vector<Tint> tints) { body_tints_ = std::move(tints); }
  void set_collider_colours(std::vector<std::array<float, 3>> colours) {
    collider_colours_ = std::move(colours);
  }
  /// Line segments drawn over everything in white (pairs of end points, m): an aim, a guide.
  void set_overlay_lines(std::vector<Eigen::Vector3d> ends) { overlay_ = std::move(ends); }

  /// Draws the world into the current framebuffer's w × h viewport. `grab_target`: where the
  /// mouse spring pulls (m), drawn as a line to the grabbed point. capture() then render().
  void draw(const World& world, const Eigen::Matrix4f& view_projection, const Eigen::Vector3d& eye,
            int width, int height, const std::optional<Eigen::Vector3d>& grab_target);
  /// The two halves of draw(), so that a program can step the world on another thread while
  /// the frame before is drawn (README.md, "Playground": frame loop): capture() reads
  /// everything a frame shows from the world (surfaces, the time for moving colliders, the
  /// grab), render() draws it with OpenGL and reads no world.
  void capture(const World& world, const std::optional<Eigen::Vector3d>& grab_target);
  void render(const Eigen::Matrix4f& view_projection, const Eigen::Vector3d& eye, int width,
              int height);

  /// The surface vertex positions (m, 3 floats each; a body without a surface: its particles)
  /// drawn by the last draw(), body by body in world.bodies() order: what a screenshot shows.
  const std::vector<std::vector<float>>& drawn_positions() const { return positions_; }

 private:
  struct Buffers {
    GLuint vao = 0, positions = 0, normals = 0, indices = 0;
    int vertices = 0, index_count = 0;
    bool network = false;  // no surface: springs as lines, particles as points
  };
  struct ColliderBuffers {
    Buffers buffers;
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  };
  void sync_bodies(const World& world);
  /// White segments (pairs of end points, 3 floats each), over everything.
  void draw_lines(const std::vector<float>& ends);
  static void release(Buffers& buffers);

  GLuint program_ = 0;
  GLint u_view_projection_ = -1, u_offset_ = -1, u_eye_ = -1, u_front_ = -1, u_back_ = -1,
        u_two_sided_ = -1, u_checker_ = -1, u_flat_ = -1;
  std::vector<BodyId> bodies_;
  std::vector<Buffers> body_buffers_;
  std::vector<ColliderBuffers> colliders_;
  Buffers line_;
  std::vector<Eigen::Vector3d> collider_offsets_;
  std::vector<Tint> body_tints_;
  std::vector<std::array<float, 3>> collider_colours_;
  std::vector<Eigen::Vector3d> overlay_;
  // What capture() read: per body its surface positions and normals (m, unit; 3 floats each),
  // the world's time (s), the grab line's two ends (m; empty without a grab).
  std::vector<std::vector<float>> positions_, normals_;
  double time_ = 0.0;
  std::vector<float> grab_line_;
};

}  // namespace ressort::playground
