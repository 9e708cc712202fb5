// The sampled hybrid controller of docs/model.md §3, lane by lane
// (core/lane_kernel.cc includes it inside the namespace of one instruction
// set, after core/lane_vector-inl.h). Included once, by lane_kernel.cc only.

struct Errors {
  L e_x, e_y, e_beta;
};
Errors TrackingErrors(const LaneState& s, const ReferenceSample& ref) {
  const L beta = s[kBeta];
  const L dx = L(ref.x_d) - s[kX], dy = L(ref.y_d) - s[kY];
  const L c = cos(beta), sn = sin(beta);
  return {c * dx + sn * dy, -sn * dx + c * dy, WrapAngle(L(ref.beta_d) - beta)};
}

struct Control {
  L u1, u2, T_L, T_R;
  Errors e;
  L V_r, beta_dot_r, S, S_beta;
  M singular;
};

// The wheel torques of (u1, u2), clamped where a lane has a limit, and the
// sums the plant then receives.
void ApplyTorques(const L& u1, const L& u2, const M& has_limit, const L& limit, Control* out) {
  const L T_L = L(0.5) * (u1 - u2), T_R = L(0.5) * (u1 + u2);
  const L cl = Clamp(T_L, -limit, limit), cr = Clamp(T_R, -limit, limit);
  out->T_L = IfElse(has_limit, cl, T_L);
  out->T_R = IfElse(has_limit, cr, T_R);
  out->u1 = IfElse(has_limit, cl + cr, u1);
  out->u2 = IfElse(has_limit, cr - cl, u2);
}

// The sampled hybrid controller (docs/model.md §3), lane by lane.
class LaneController {
 public:
  LaneController(const LaneSharedInputs& shared, const LaneRunInputs* lanes, int n) : Ts_(shared.Ts) {
    for (int p = 0; p < kNumPlantParams; ++p) PlantParamAt(nominal_, p) = L(shared.nominal[p]);
    for (int g = 0; g < kNumGains; ++g) k_[g] = Gather(n, [&](int i) { return lanes[i].gains[g]; });
    r1_ = Gather(n, [&](int i) { return lanes[i].r1; });
    r2_ = Gather(n, [&](int i) { return lanes[i].r2; });
    c2_ = Gather(n, [&](int i) { return lanes[i].c2; });
    c4_ = Gather(n, [&](int i) { return lanes[i].c4; });
    eps_ = Gather(n, [&](int i) { return lanes[i].eps; });
    floor_slope1_ = r1_ * exp((r1_ - L(1.0)) * log(eps_));
    floor_slope2_ = r2_ * exp((r2_ - L(1.0)) * log(eps_));
    const L phi = Gather(n, [&](int i) { return lanes[i].boundary_layer; });
    layered_ = phi > L(0.0);
    phi_ = IfElse(layered_, phi, L(1.0));
    has_limit_ = Gather(n, [&](int i) { return lanes[i].has_limit ? 1.0 : 0.0; }) != L(0.0);
    limit_ = Gather(n, [&](int i) { return lanes[i].has_limit ? lanes[i].torque_limit : 0.0; });
  }

  const M& has_limit() const { return has_limit_; }
  const L& limit() const { return limit_; }

  Control Step(const LaneState& s, const ReferenceSample& ref) {
    enum { kx, kbeta, c1, c2, c3, c4, c5, k1, k2, k3, k4, gamma, zeta };
    const L v = s[kV], beta_dot = s[kBetaDot];
    Control out;
    out.e = TrackingErrors(s, ref);
    const L& e_x = out.e.e_x;
    const L& e_y = out.e.e_y;
    const L& e_beta = out.e.e_beta;

    // Backstepping kinematic law (eq. 40, corrected).
    const L Vd(ref.V_d);
    if (ref.V_d == 0 && ref.V_d_dot == 0) {
      // Standing still: the terms in V_d vanish (and so does atan(e_y V_d)).
      out.V_r = k_[kx] * e_x + beta_dot * e_y;
      out.beta_dot_r = L(ref.beta_dot_d) + k_[kbeta] * e_beta;
    } else {
      out.V_r = k_[kx] * e_x + beta_dot * e_y + Vd * cos(e_beta);
      out.beta_dot_r = L(ref.beta_dot_d) +
                       (L(ref.V_d_dot) * e_y + Vd * Vd * sin(e_beta) - Vd * beta_dot * e_x) /
                           (L(1.0) + (e_y * Vd) * (e_y * Vd)) +
                       k_[kbeta] * (e_beta + atan(e_y * Vd));
    }

    // Backward differences over one sample; zero at the first sample.
    const L Ts(Ts_);
    const L V_r_dot = has_prev_ ? (out.V_r - V_r_prev_) / Ts : L(0.0);
    const L beta_ddot_r = has_prev_ ? (out.beta_dot_r - beta_dot_r_prev_) / Ts : L(0.0);

    const AffineDynamics<L> a = ComputeAffineDynamics(nominal_, s);

    // Two-layer fast terminal sliding surface (eqs. 45-46) and the law for u1 (eq. 47).
    const L e_alpha = -s[kAlpha], e_alpha_dot = -s[kAlphaDot];
    const L e_x1_dot = out.V_r - v;
    const Terminal tx = TerminalTerms(e_x1_, r1_, eps_, floor_slope1_), ta = TerminalTerms(e_alpha, r2_, eps_, floor_slope2_);
    const L S_x = e_x1_dot + k_[c1] * e_x1_ + c2_ * tx.sig;
    const L S_alpha = e_alpha_dot + k_[c3] * e_alpha + c4_ * ta.sig;
    out.S = k_[zeta] * S_alpha + k_[gamma] * S_x;
    const L den = k_[zeta] * a.g1 + k_[gamma] * a.g2;
    out.singular = AbsOf(den) < L(1e-12);
    const L u1 = (k_[zeta] * (-a.f1 + k_[c3] * e_alpha_dot + c4_ * ta.slope * e_alpha_dot) +
                  k_[gamma] * (V_r_dot - a.f2 + k_[c1] * e_x1_dot + c2_ * tx.slope * e_x1_dot) +
                  k_[k1] * Switch(out.S) + k_[k2] * out.S) /
                 den;

    // Conventional SMC for the heading (eqs. 52-56).
    const L e_beta1_dot = out.beta_dot_r - beta_dot;
    out.S_beta = e_beta1_dot + k_[c5] * e_beta1_;
    const L u2 =
        (beta_ddot_r - a.f3 + k_[c5] * e_beta1_dot + k_[k3] * Switch(out.S_beta) + k_[k4] * out.S_beta) / a.g3;

    ApplyTorques(IfElse(out.singular, L(std::nan("")), u1), u2, has_limit_, limit_, &out);

    // Forward Euler on the controller's integral states, after the torques.
    e_x1_ = e_x1_ + Ts * e_x1_dot;
    e_beta1_ = e_beta1_ + Ts * e_beta1_dot;
    V_r_prev_ = out.V_r;
    beta_dot_r_prev_ = out.beta_dot_r;
    has_prev_ = true;
    return out;
  }

 private:
  // sgn(s), or its boundary-layer saturation where the lane has one.
  L Switch(const L& s) const { return IfElse(layered_, Clamp(s / phi_, L(-1.0), L(1.0)), Sign(s)); }

  double Ts_;
  PlantParamsT<L> nominal_;
  L k_[kNumGains];
  L r1_, r2_, c2_, c4_, eps_, floor_slope1_, floor_slope2_, phi_, limit_;
  M layered_, has_limit_;
  L e_x1_, e_beta1_, V_r_prev_, beta_dot_r_prev_;
  bool has_prev_ = false;
};

