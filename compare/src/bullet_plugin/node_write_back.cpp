// Writing a Ressort step back into a btSoftBody (compare/README.md §16.1). The trees are kept as
// btSoftBody::predictMotion keeps them: leaves enlarged by the node's motion over three steps
// (velmrg) and refitted only when a node leaves its box by more than a quarter of the margin
// (updmrg), so the broad phase and the contact detection see the same boxes as with Bullet's
// own solver.
#include "node_write_back.hpp"

#include <BulletCollision/BroadphaseCollision/btDbvt.h>

#include "vectors.hpp"

namespace ressort::bullet::detail {

void write_step(btSoftBody& body, double h, const Eigen::Matrix3Xd& previous,
                const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v) {
  btSoftBody::SolverState& sst = body.m_sst;
  sst.sdt = h;
  sst.isdt = 1.0 / h;
  sst.velmrg = 3.0 * h;
  sst.radmrg = body.getCollisionShape()->getMargin();
  sst.updmrg = 0.25 * sst.radmrg;
  for (int i = 0; i < body.m_nodes.size(); ++i) {
    btSoftBody::Node& node = body.m_nodes[i];
    node.m_q = bt(previous.col(i));
    node.m_x = bt(x.col(i));
    node.m_v = bt(v.col(i));
  }
  body.updateBounds();
  for (int i = 0; i < body.m_nodes.size(); ++i) {
    btSoftBody::Node& node = body.m_nodes[i];
    btDbvtVolume volume = btDbvtVolume::FromCR(node.m_x, sst.radmrg);
    body.m_ndbvt.update(node.m_leaf, volume, node.m_v * sst.velmrg, sst.updmrg);
  }
  if (!body.m_fdbvt.empty()) {
    const btVector3 margin(sst.radmrg, sst.radmrg, sst.radmrg);
    for (int f = 0; f < body.m_faces.size(); ++f) {
      btSoftBody::Face& face = body.m_faces[f];
      const btVector3 corners[3] = {face.m_n[0]->m_x, face.m_n[1]->m_x, face.m_n[2]->m_x};
      btDbvtVolume volume = btDbvtVolume::FromPoints(corners, 3);
      volume.Expand(margin);
      const btVector3 velocity = (face.m_n[0]->m_v + face.m_n[1]->m_v + face.m_n[2]->m_v) / 3.0;
      body.m_fdbvt.update(face.m_leaf, volume, velocity * sst.velmrg, sst.updmrg);
    }
  }
  body.m_rcontacts.resizeNoInitialize(0);  // resize(0) copies an uninitialized RContact
  body.m_scontacts.resizeNoInitialize(0);
  body.m_ndbvt.optimizeIncremental(1);
  body.m_fdbvt.optimizeIncremental(1);
}

void write_nodes(btSoftBody& body, const Eigen::Matrix3Xd& x, const Eigen::Matrix3Xd& v) {
  for (int i = 0; i < body.m_nodes.size(); ++i) {
    body.m_nodes[i].m_x = bt(x.col(i));
    body.m_nodes[i].m_v = bt(v.col(i));
  }
}

}  // namespace ressort::bullet::detail
