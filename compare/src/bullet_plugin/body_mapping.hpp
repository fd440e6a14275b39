#pragma once
// A btSoftBody as a Ressort body definition (compare/README.md §16.2): nodes → particles, links →
// springs, faces → surface triangles.

#include <BulletSoftBody/btSoftBody.h>

#include <map>
#include <ressort/body_def.hpp>

#include "ressort/bullet/solver_settings.hpp"

namespace ressort::bullet::detail {

/// The body definition of `body` now: positions m_x, velocities m_v, masses 1/m_im, pins where
/// m_im = 0, one spring per link with rest length m_rl and the material of `links` (by link
/// index) or else `material`, one triangle per face. The caller brings m_rl up to date first
/// (btSoftBody::updateConstants when m_bUpdateRtCst is set).
BodyDef body_def(const btSoftBody& body, const LinkMaterial& material,
                 const std::map<int, LinkMaterial>& links);

/// The index of `node` in body.m_nodes.
int node_index(const btSoftBody& body, const btSoftBody::Node* node);

}  // namespace ressort::bullet::detail
