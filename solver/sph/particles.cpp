#include "solver/sph/particles.hpp"

#include <algorithm>

namespace adl::sph {
namespace {

void apply(std::vector<double>& a, const std::vector<size_t>& perm, std::vector<double>& s) {
  s.resize(a.size());
  for (size_t k = 0; k < perm.size(); ++k) s[k] = a[perm[k]];
  a.swap(s);
}
template <class T>
void apply_small(std::vector<T>& a, const std::vector<size_t>& perm) {
  std::vector<T> s(a.size());
  for (size_t k = 0; k < perm.size(); ++k) s[k] = a[perm[k]];
  a.swap(s);
}

}  // namespace

void Neutrals::resize(size_t n) {
  for (auto* a : {&z, &v, &v_half, &mass, &h, &rho, &acc, &acc_pressure, &acc_drag, &acc_gravity, &sigma,
                  &vd, &rho_i, &B, &u, &dudt})
    a->assign(n, 0.0);
  flag.assign(n, std::uint8_t(Flag::Cloud));
  id.assign(n, 0);
}

void Neutrals::permute(const std::vector<size_t>& perm, std::vector<double>& s) {
  for (auto* a : {&z, &v, &v_half, &mass, &h, &rho, &acc, &acc_pressure, &acc_drag, &acc_gravity, &sigma,
                  &vd, &rho_i, &B, &u, &dudt})
    apply(*a, perm, s);
  apply_small(flag, perm);
  apply_small(id, perm);
}

void Ions::resize(size_t n) {
  for (auto* a : fields()) a->assign(n, 0.0);
  flag.assign(n, std::uint8_t(Flag::Cloud));
  id.assign(n, 0);
}

void Ions::permute(const std::vector<size_t>& perm, std::vector<double>& s) {
  for (auto* a : fields()) apply(*a, perm, s);
  apply_small(flag, perm);
  apply_small(id, perm);
}

void Ions::keep_only(const std::vector<char>& keep) {
  size_t w = 0;
  for (size_t r = 0; r < z.size(); ++r) {
    if (!keep[r]) continue;
    if (w != r) {
      for (auto* a : fields()) (*a)[w] = (*a)[r];
      flag[w] = flag[r];
      id[w] = id[r];
    }
    ++w;
  }
  for (auto* a : fields()) a->resize(w);
  flag.resize(w);
  id.resize(w);
}

void Ions::padded(size_t below, size_t above, Ions& out) const {
  const size_t n = z.size(), total = below + n + above;
  const auto src = const_cast<Ions&>(*this).fields();  // read only
  const auto dst = out.fields();
  for (size_t f = 0; f < src.size(); ++f) {
    dst[f]->assign(total, 0.0);
    std::copy(src[f]->begin(), src[f]->end(), dst[f]->begin() + long(below));
  }
  out.flag.assign(total, std::uint8_t(Flag::Boundary));
  std::copy(flag.begin(), flag.end(), out.flag.begin() + long(below));
  out.id.assign(total, -1);
  std::copy(id.begin(), id.end(), out.id.begin() + long(below));
}

}  // namespace adl::sph
