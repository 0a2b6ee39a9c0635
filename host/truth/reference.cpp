#include "truth/reference.h"

#include "truth/brdf.h"

namespace facet::ref {

namespace {
truth::Vec3<double> vec(const glm::dvec3& w) { return {w.x, w.y, w.z}; }
}  // namespace

Terms eval(const Material& m, const glm::dvec3& l, const glm::dvec3& v) {
  const truth::Terms<double> t = truth::eval(m, vec(l), vec(v));
  Terms r;
  r.D = t.D(), r.G1v = t[FACET_TERM_G1V], r.G1l = t[FACET_TERM_G1L], r.G = t[FACET_TERM_G];
  r.F = {t.F(0), t.F(1), t.F(2)};
  r.f = {t.f(0), t.f(1), t.f(2)};
  r.valid = t.valid;
  return r;
}

double ndf_D(const Material& m, const glm::dvec3& h) { return truth::ndf_D(m, vec(h)); }

double smith_lambda(const Material& m, const glm::dvec3& w) { return truth::smith_lambda(m, vec(w)); }

glm::dvec3 broad(const Material& m, double nl, double nv) {
  const auto f = truth::broad(m, nl, nv);
  return {f[0], f[1], f[2]};
}

double masking_G1(const Material& m, const glm::dvec3& o, const glm::dvec3& mf) {
  return truth::masking_G1(m, vec(o), vec(mf));
}

}  // namespace facet::ref
