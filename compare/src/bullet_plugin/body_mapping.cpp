// btSoftBody → BodyDef (compare/README.md §16.2).
#include "body_mapping.hpp"

#include "vectors.hpp"

namespace ressort::bullet::detail {

int node_index(const btSoftBody& body, const btSoftBody::Node* node) {
  return static_cast<int>(node - &body.m_nodes[0]);
}

BodyDef body_def(const btSoftBody& body, const LinkMaterial& material,
                 const std::map<int, LinkMaterial>& links) {
  const int n = body.m_nodes.size();
  BodyDef def;
  def.positions.resize(3, n);
  def.velocities.resize(3, n);
  def.masses.resize(n);
  double free_mass = 0.0;
  int free_count = 0;
  for (int i = 0; i < n; ++i) {
    const btSoftBody::Node& node = body.m_nodes[i];
    def.positions.col(i) = eigen(node.m_x);
    def.velocities.col(i) = eigen(node.m_v);
    if (node.m_im > 0) {
      def.masses(i) = 1.0 / node.m_im;
      free_mass += def.masses(i);
      ++free_count;
    } else {
      def.pins.push_back(i);
    }
  }
  // A pinned node's mass is lost in Bullet (m_im = 0); a pinned particle's mass does not move it,
  // so any positive value steps the same. The mean free mass keeps the guard's energy scale
  // (guard.hpp) that of the body.
  const double pin_mass = free_count > 0 ? free_mass / free_count : 1.0;
  for (const int pin : def.pins) def.masses(pin) = pin_mass;

  def.springs.reserve(static_cast<std::size_t>(body.m_links.size()));
  for (int l = 0; l < body.m_links.size(); ++l) {
    const btSoftBody::Link& link = body.m_links[l];
    const auto own = links.find(l);
    const LinkMaterial& m = own != links.end() ? own->second : material;
    def.springs.push_back({.i = node_index(body, link.m_n[0]),
                           .j = node_index(body, link.m_n[1]),
                           .rest_length = link.m_rl,
                           .stiffness = m.stiffness,
                           .damping = m.damping});
  }
  def.triangles.reserve(static_cast<std::size_t>(body.m_faces.size()));
  for (int f = 0; f < body.m_faces.size(); ++f) {
    const btSoftBody::Face& face = body.m_faces[f];
    def.triangles.push_back({node_index(body, face.m_n[0]), node_index(body, face.m_n[1]),
                             node_index(body, face.m_n[2])});
  }
  return def;
}

}  // namespace ressort::bullet::detail
