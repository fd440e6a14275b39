#include "ressort/compare/bullet_network.hpp"

#include "bullet_backend.hpp"

namespace ressort::compare {

struct BulletNetwork::Impl {
  std::unique_ptr<detail::BulletBackend> backend;
};

BulletNetwork::BulletNetwork(const Model& model, const State& initial, double h, BulletMode mode,
                             const BulletOptions& options)
    : mapping_(plan_bullet_mapping(model, initial, h, mode)), h_(h), impl_(new Impl) {
  build(model, initial, options);
}

BulletNetwork::BulletNetwork(const scene::Scene& scene, double h, BulletMode mode,
                             const BulletOptions& options)
    : mapping_(plan_bullet_mapping(scene, h, mode)), h_(h), impl_(new Impl) {
  build(scene.model, scene.initial, options);
}

void BulletNetwork::build(const Model& model, const State& initial, const BulletOptions& options) {
  impl_->backend = mapping_.mode == BulletMode::classic
                       ? detail::make_classic_backend(model, initial, h_, mapping_, options)
                       : detail::make_deformable_backend(model, initial, h_, mapping_, options);
  // The network Bullet steps, for the energy: the scene's masses and gravity, Bullet's links
  // with the k and c they were given and the rest lengths Bullet holds.
  link_model_.mass = model.mass;
  link_model_.pinned = model.pinned;
  link_model_.gravity = model.gravity;
  const std::vector<double> rl = impl_->backend->rest_lengths();
  for (std::size_t k = 0; k < model.springs.size(); ++k) {
    const Spring& s = model.springs[k];
    const LinkParameters& p = mapping_.links[k];
    link_model_.springs.push_back({s.i, s.j, rl[k], p.stiffness, p.damping});
  }
  state_.x = initial.x;
  state_.v = initial.v;
  for (int i = 0; i < model.size(); ++i)
    if (model.is_pinned(i)) state_.v.col(i).setZero();
  state_.t = initial.t;
  state_.step = initial.step;
}

BulletNetwork::~BulletNetwork() = default;

void BulletNetwork::step() {
  step_unobserved();
  sync();
}

void BulletNetwork::step_unobserved() {
  impl_->backend->step(h_);
  ++state_.step;
  state_.t = static_cast<double>(state_.step) * h_;
}

void BulletNetwork::sync() { impl_->backend->read(state_.x, state_.v); }

Energy BulletNetwork::energy() const { return compute_energy(link_model_, state_); }

std::vector<double> BulletNetwork::bullet_rest_lengths() const {
  return impl_->backend->rest_lengths();
}

std::int64_t BulletNetwork::body_contacts() const { return impl_->backend->body_contacts(); }

}  // namespace ressort::compare
