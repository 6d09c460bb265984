// ============================================================================================
// Linear-quadratic optimal control QP: Mehrotra primal-dual interior point, Newton systems by a
// Riccati recursion (fixed sizes, no heap, O(N) per iteration)
// ============================================================================================
//
// This file is pasted verbatim into emitted solvers, inside the solver's namespace, after
// `#include <cmath>` and `using Scalar = double;` (or float). It uses only <cmath>.
//
// PROBLEM (Ocp below)
//
//   min  Σₖ₌₀ᴺ⁻¹ ½xₖᵀQₖxₖ + uₖᵀSₖxₖ + ½uₖᵀRₖuₖ + qₖᵀxₖ + rₖᵀuₖ  + ½x_NᵀQ_N x_N + q_Nᵀx_N
//        + Σⱼ ½Hgⱼgⱼ² + fgⱼgⱼ  + Σ_soft sides ρ·vᵢ
//   s.t. xₖ₊₁ = Aₖxₖ + Bₖuₖ + bₖ  (x₀ given),
//        lowerᵢ ≤ Cₖxₖ + Dₖuₖ ≤ upperᵢ  per row i of stage k (C_N x_N on the terminal rows),
//        relaxed by gⱼ ≥ 0 on both sides for a row with a shared slack j (lower − gⱼ ≤ … ≤ upper + gⱼ),
//        or by a violation vᵢ ≥ 0 per side, costing ρ·vᵢ, on a soft row (penalty ρ > 0).
//
//   Every finite side is one inequality cᵢ(z) ≥ 0 with sign σ = +1 (lower) or −1 (upper):
//        cᵢ = σ(valueᵢ − boundᵢ) [+ gⱼ | + vᵢ],   valueᵢ = Cₖ[i]xₖ + Dₖ[i]uₖ,
//   A hard row with lower = upper (an equality) has no interior; its sides are moved apart by
//   ε_eq·(1 + |bound|) each (ε_eq = 1e-11 double, 1e-6 float: below the tolerance, above rounding).
//   vᵢ ≥ 0, gⱼ ≥ 0 are inequalities too (their slack is the variable itself). z = (u₀, x₁, …,
//   x_N, g, v). With slacks tᵢ ≥ 0 and multipliers λᵢ ≥ 0 (m pairs in all), the KKT conditions are
//        r_d = ∇J(z) + J_eᵀy − Gᵀλ = 0      (dual: Lagrangian gradient, y the costates)
//        r_e = Aₖxₖ + Bₖuₖ + bₖ − xₖ₊₁ = 0   (dynamics)
//        r_p = c(z) − t = 0                  (primal, G = ∂c/∂z)
//        tᵢλᵢ = 0,   t, λ ≥ 0                 (complementarity)
//
// THE METHOD: Mehrotra's predictor–corrector (Mehrotra 1992; Wright, "Primal-Dual Interior-Point
// Methods", 1997, ch. 10; for this stage structure Rao, Wright & Rawlings 1998, "Application of
// interior-point methods to model predictive control", and HPIPM, Frison & Diehl 2020).
//
//   Newton system at (z, y, t, λ), for a right-hand side r_c of the complementarity:
//        H Δz + J_eᵀΔy − GᵀΔλ = −r_d,   J_e Δz = −r_e,   G Δz − Δt = −r_p,   Λ Δt + T Δλ = −r_c.
//   Eliminating Δt = GΔz + r_p and Δλ = −(r_c + ΛΔt)/t side by side (Σ = Λ/T, w = T⁻¹(r_c + Λr_p)):
//        (H + GᵀΣG) Δz + J_eᵀΔy = −(r_d + Gᵀw),    J_e Δz = −r_e,
//   an equality-constrained LQ problem in Δz with the same stage structure, where the barrier
//   adds C'ΣC, D'ΣC, D'ΣD to Q, S, R of each stage (C_N'ΣC_N to Q_N) and C'e, D'e to the linear
//   terms, per row d = Σ_lower + Σ_upper and e = w_lower − w_upper.
//
//   Soft rows, eliminated row-wise. vᵢ appears in its side (Σ_s, w_s) and in vᵢ ≥ 0 (Σ_v, w_v).
//   Its Newton equation  (Σ_s + Σ_v)Δv + Σ_s σΔvalue = ρ_v,  ρ_v = −(ρ − λ_s − λ_v) − w_s − w_v,
//   gives Δv = (ρ_v − Σ_s σΔvalue)/(Σ_s + Σ_v); substituted, the side acts on the row like a hard
//   side with Σ_eff = Σ_sΣ_v/(Σ_s + Σ_v) and w_eff = w_s + Σ_s ρ_v/(Σ_s + Σ_v).
//
//   Riccati recursion (the LQ problem's dynamic programming; value function ½ΔxᵀPₖΔx + pₖᵀΔx):
//        P_N = Q̃_N,   for k = N−1 … 0:
//          Reₖ = R̃ₖ + BᵀPₖ₊₁B,  Seₖ = S̃ₖ + BᵀPₖ₊₁A,  Qeₖ = Q̃ₖ + AᵀPₖ₊₁A      (tilde: with barrier)
//          Reₖ = LₖLₖᵀ (Cholesky),  Yₖ = Lₖ⁻¹Seₖ,  Kₖ = −Lₖ⁻ᵀYₖ = −Reₖ⁻¹Seₖ,
//          Pₖ = Qeₖ − YₖᵀYₖ = Qeₖ − SeₖᵀReₖ⁻¹Seₖ                        (P₀ is not needed: Δx₀ = 0)
//   and for each right-hand side (linear terms ℓx, ℓu, dynamics offsets b̃ = r_e):
//        p_N = ℓx_N,   hₖ = Pₖ₊₁b̃ₖ + pₖ₊₁,   ℓeₖ = ℓuₖ + Bᵀhₖ,   kₖ = −Reₖ⁻¹ℓeₖ,
//        pₖ = ℓxₖ + Aᵀhₖ + Kₖᵀℓeₖ;
//   forward: Δx₀ = 0, Δuₖ = KₖΔxₖ + kₖ, Δxₖ₊₁ = AΔxₖ + BΔuₖ + b̃ₖ, Δyₖ₊₁ = Pₖ₊₁Δxₖ₊₁ + pₖ₊₁.
//   Cost per stage O(NX³ + NX²NU) for the factorisation, O(NX² + NX·NU) per right-hand side.
//   Regularisation: a Cholesky pivot of Re that is not above kPivot·max diag(Re) (R = 0 with a
//   direction no cost reaches, or rounding) is replaced by kRegularization·max diag(Re) (√ε
//   relative), a static regularisation of that pivot only; an Re with no positive diagonal or a
//   non-finite value is kNumericalFailure. With R = 0 the method works as long as every input
//   direction is costed through the dynamics (Q, Q_N) or the barrier of its rows.
//
//   Shared slacks g (bordered system). g couples every stage. With F the coupling columns
//   (per stage C'φⱼ, D'φⱼ, φ = Σ_lower − Σ_upper on the rows of gⱼ), the step solves
//        [ K  F  ] [Δz]   = −[ ℓ  ]      K: the LQ system above (with its dynamics),
//        [ Fᵀ Hgg] [Δg]      [ ℓ_g]      Hgg = diag(Hgⱼ + Σ_gⱼ + Σ of the sides of gⱼ).
//   The LQ solve is linear in its linear term: Δz = z₀ + Σⱼ ZⱼΔgⱼ with z₀ the LQ solution for ℓ
//   and Zⱼ the one for the linear term Fⱼ and no offsets (one per gⱼ and iteration, with the
//   factorisation reused). Then (Hgg + FᵀZ)Δg = −ℓ_g − Fᵀz₀, an NG×NG positive definite system
//   (Hgg − FᵀK⁻¹F, the Schur complement), by Cholesky. Cost O(N·NG) right-hand sides.
//
//   Iteration:
//     1. residuals at the current point; stop if the KKT tests below hold;
//     2. factorise (barrier weights Σ, Riccati, the Zⱼ and the Schur complement);
//     3. predictor (affine) step: r_c = tλ; α_aff = largest step in [0, 1] keeping t, λ ≥ 0;
//        μ_aff = (t + α_aff Δt)ᵀ(λ + α_aff Δλ)/m, centring σ = (μ_aff/μ)³;
//     4. corrector: r_c = tλ + Δt_affΔλ_aff − σμ, same factorisation;
//     4a. if the primal and dual tests below hold and the corrector's step (5.) would raise μ,
//        it is replaced by the centring step r_c = tλ − σμ, without the second-order term
//        (Mehrotra's heuristic can stall or cycle when the predictor is blocked early: Cartis
//        2009; Salahi, Peng & Terlaky 2007 safeguard it through σ instead);
//     5. one step length α = min(1, τ·α_max), τ = max(0.998, 1 − μ) (0.998 with equality rows),
//        for primal and dual alike.
//   Start (Mehrotra's heuristic): z = 0, y = 0, t = λ = 1, g = v = 1; one affine full step; then
//   the slacks and multipliers are shifted to be positive and balanced:
//        δt = max(−1.5·min t, 0), δλ = max(−1.5·min λ, 0),
//        t ← t + δt + ½(t+δt)ᵀ(λ+δλ)/Σ(λ+δλ),   λ ← λ + δλ + ½(t+δt)ᵀ(λ+δλ)/Σ(t+δt).
//
// TERMINATION (tolerance ε; default 1e-9 double, 1e-5 float)
//   primal:  ‖(r_e, r_p)‖∞ ≤ ε·(1 + the largest |term| in them: values, bounds, Ax + Bu, b, x, t)
//   dual:    ‖r_d‖∞ ≤ ε·(1 + the largest |term| in it: Hz, linear costs, Jᵀy, Gᵀλ)
//   complementarity: the duality gap tᵀλ ≤ ε·(1 + |J|), J the objective at the iterate (tᵀλ
//            scales with the cost as J does; the mean μ = tᵀλ/m is then ≤ ε(1 + |J|)/m)
//   kOptimal only if all three hold at the returned point.
//   Infeasible: a Farkas certificate read off the diverging multipliers. If W = Gᵀλ − J_eᵀy ≈ 0
//   and γ = λᵀh + yᵀe₀ > 0 (h: the constant part of the sides, cᵢ = Gᵢz − hᵢ; e₀ the dynamics'
//   constant part), every feasible z would satisfy 0 ≤ λᵀc(z) = Wᵀz − γ, i.e. ‖z‖₁ ≥ γ/‖W‖∞.
//   kInfeasible when γ > 0 and ‖W‖∞ ≤ ε·γ/(1 + ‖z‖∞) (a feasible point would need to be 1/ε
//   times larger than the iterate), or up front when a hard row has lower > upper or a stage-0
//   hard row without inputs is violated by x₀.
//
// POLISH (double only; as OSQP and the Ipopt reference do)
//   The interior point stops at a relative tolerance, which penalty terms (soft rows, shared
//   slacks) make loose in absolute terms. So the active set is read off the iterate (a side is
//   active where λ ≫ t, inactive where t ≫ λ, else by the rates of the last step, Tapia's
//   indicators; g_j = 0 likewise; a soft side with λ_v < v is violated and adds its linear
//   penalty), and the equality-constrained problem on it is solved by the method of multipliers
//   with a fixed penalty ϱ = 1e7·max diag(Q, R, Hg)/‖row‖² per active side: each iteration one LQ
//   solve with the Riccati factorisation of H + ϱG_AᵀG_A (factorised once), z ← argmin of the
//   augmented Lagrangian, λ ← λ − ϱc_A(z), until c_A and r_d are at rounding level (at most 8;
//   given up when c_A stops shrinking, at convergence only while c_A is above 1e-8 relative).
//   The multipliers carry about ϱ·(the rounding of c_A), above the dual tolerance where curvature
//   lies far below the scale (R = 0 and a small input-change weight): a point that fails the dual
//   test alone is solved again on the same set with ϱ/100 (one more factorisation).
//   The polished point (t = max(c, 0), multipliers clipped to their sign) is accepted only if the
//   KKT tests above hold at it and its KKT error is below the interior point's; else one
//   active-set correction (sides with λ < 0 leave, violated sides enter) and another try, twice at
//   most. A polish is tried once the KKT tests hold with 1e6·ε (again after each tenfold drop of
//   the KKT error), at convergence, and for up to 4 interior-point iterations past it; a rejected
//   polish restores the iterate. A polish is also tried where the interior point stops at
//   max_iterations or loses its step (factorisation failure): accepted, the status is kOptimal.
//   OcpResult::polished tells which point was returned. Cost: one factorisation and a few LQ
//   solves per attempt, O(N).
//
// WARM START (double only; OcpSettings::warm_start)
//   Closed-loop QPs change little from one sampling period to the next, and so does their active
//   set. An optimal solve keeps its active set (the polish's modes and multipliers, or the
//   interior point's classified as above when no polish was accepted). The next solve first
//   solves the equality-constrained problem on that set, as the polish does (factorisation of
//   H + ϱG_AᵀG_A, the method of multipliers from the kept multipliers). After two of its solves
//   the multipliers' signs and the sides' values are known well enough: if a side would change by
//   the polish's primal-dual rule (negative multipliers leave, violated sides enter), the set is
//   corrected and solved again; if none would, the solve goes on to rounding level. The point is
//   the result (OcpResult::warm; no interior-point iteration) when it passes the KKT tests of
//   TERMINATION (after POLISH's retry with ϱ/100 if the dual test alone fails) and still no side
//   would change (the KKT tests alone pass a wrong-signed multiplier clipped to zero when the
//   dual residual's scale is large). Otherwise the interior point starts from its central
//   point as without a warm start, the attempt's cost added
//   (OcpResult::warm_rounds sets were tried): after min(kWarmCorrections + 1, max_iterations)
//   sets, each about an interior-point iteration's work, or as soon as a correction changes more
//   than 2c + 2 sides after one that changed c (the rule then swings between large sets, tens of
//   sides on dyn_coupled_hp100's tube rows, instead of converging). With shift_warm_start the
//   kept set moves one stage on first (row i of stage k takes stage k + 1's; the last stage and
//   the terminal rows keep theirs), for problems whose stage k is the last period's stage k + 1.
//   A failed solve forgets the set, and so does a solve without warm_start.
//
// STRUCTURE: detected once per solve and skipped in the factorisation, the solves and the
//   residuals: the zero rows and columns of every A_k and the zero rows of every B_k (the emitted
//   problems' carried inputs: A = [A_model 0; 0 0], B = 0 on held stages), and the zero
//   coefficients of every row (the emitted rows have one or two: input bounds, rates du − p, tube
//   rows on one state), so that the barrier terms C'ΣC, D'ΣC, D'ΣD, the row values and Gᵀλ run
//   over a row's nonzeros. P_k is kept exactly symmetric, so products with it go by its rows;
//   matrix–vector products keep their NX (NU) sums side by side in local arrays, each in index
//   order. Skipped terms are zeros and no sum changes its order: none of this changes a rounding.
//
// STATUS
//   kOptimal          the tests above hold at the returned point.
//   kMaxIterations    max_iterations predictor–corrector iterations; the result is the last iterate.
//   kInfeasible       see above; the result is the last iterate.
//   kNumericalFailure non-finite data, a slack index outside [−1, NG), a row with both a penalty
//                     and a slack, Hg < 0, a penalty < 0, an Re without a positive diagonal or a
//                     Schur complement that is not positive definite, or a non-finite iterate.
//   The result's x, u, g are always finite (the last finite iterate, else zero).
//   `iterations` counts predictor–corrector iterations (not the starting step).
// ============================================================================================

namespace ocp {

constexpr Scalar kOcpInfinity = Scalar(1e20);  // |bound| >= this: the side does not exist

enum class OcpStatus { kOptimal, kMaxIterations, kInfeasible, kNumericalFailure };

struct OcpSettings {
  Scalar tolerance;       // relative KKT tolerance (see TERMINATION); <= 0 selects the default
  int max_iterations;     // predictor-corrector iterations
  bool warm_start;        // try the last solve's active set first (see WARM START)
  bool shift_warm_start;  // with warm_start: that set moved one stage on (stage k takes k + 1's)
};

// N stages k = 0..N-1 with state x_k (NX; x_0 given) and input u_k (NU); terminal state x_N.
// NC rows per stage k < N on (x_k, u_k), NCN rows on x_N, NG shared slacks g >= 0.
template <int N, int NX, int NU, int NC, int NCN, int NG>
struct Ocp {
  static_assert(N >= 1, "the horizon needs at least one stage (N >= 1)");
  static_assert(NX >= 1 && NU >= 1, "states and inputs need at least one component each (NX, NU >= 1)");
  static_assert(NC >= 0 && NCN >= 0 && NG >= 0, "negative number of rows or shared slacks");
  static_assert(NG <= 127, "slack indices are signed char: at most 127 shared slacks");
  static constexpr int kNc = NC > 0 ? NC : 1;
  static constexpr int kNcn = NCN > 0 ? NCN : 1;
  static constexpr int kNg = NG > 0 ? NG : 1;
  Scalar x0[NX];
  Scalar A[N][NX][NX], B[N][NX][NU], b[N][NX];           // x_{k+1} = A_k x_k + B_k u_k + b_k
  Scalar Q[N + 1][NX][NX], S[N][NU][NX], R[N][NU][NU];   // ½x'Qx + u'Sx + ½u'Ru (Q[N] terminal)
  Scalar q[N + 1][NX], r[N][NU];                         // + q'x + r'u
  Scalar C[N][kNc][NX], D[N][kNc][NU], lower[N][kNc], upper[N][kNc];  // lower <= Cx + Du <= upper
  Scalar CN[kNcn][NX], lowerN[kNcn], upperN[kNcn];       // on x_N
  Scalar penalty[N][kNc], penaltyN[kNcn];                // > 0: soft row (L1 penalty per side)
  signed char slack[N][kNc], slackN[kNcn];               // >= 0: relaxed by g_j; -1: none
  Scalar Hg[kNg], fg[kNg];                               // cost ½Hg g² + fg g of each g_j
};

template <int N, int NX, int NU, int NC, int NCN, int NG>
struct OcpResult {
  Scalar x[N + 1][NX], u[N][NU], g[NG > 0 ? NG : 1];
  Scalar objective;        // the cost at (x, u, g) incl. k = 0 terms and the soft rows' penalties
  int iterations;          // predictor-corrector iterations
  Scalar primal_residual;  // max violation of dynamics, hard and slack-relaxed rows, g >= 0
  Scalar dual_residual;    // ‖Lagrangian gradient‖∞
  bool polished;           // the point is the active-set polish of the interior-point iterate (see POLISH)
  bool warm;               // the point is the active-set solve of the warm start (no interior point)
  int warm_rounds;         // active sets tried by the warm start (0: none)
};

// One constraint row's interior-point state; sides 0 = lower, 1 = upper (zero if absent).
struct OcpRowState {
  Scalar t[2], lam[2];    // slack of the side and its multiplier
  Scalar v[2], lamv[2];   // soft rows: violation variable v >= 0 of the side, multiplier of v >= 0
  Scalar rp[2];           // primal residual c - t
  Scalar rc[2], rcv[2];   // complementarity right-hand sides of the current solve
  Scalar dt[2], dlam[2], dv[2], dlamv[2];  // Newton step
  Scalar weight;          // d: the row's barrier weight in C'dC, D'dC, D'dD
  Scalar coupling;        // slack rows: Σ_lower − Σ_upper, the row's entry of g_j's column
  Scalar base[2], rho[2];  // polish: the side's multiplier and its penalty
  signed char mode[2];     // polish: 0 inactive, 1 active (equality), 2 soft side violated (v > 0)
};

template <int N, int NX, int NU, int NC, int NCN, int NG>
struct OcpWorkspace {
  static constexpr int kNg = NG > 0 ? NG : 1;
  static constexpr int kRows = N * NC + NCN > 0 ? N * NC + NCN : 1;
  static constexpr int kZ = NG > 0 ? N + 1 : 1;  // the g columns' stages (none without g)
  // Iterate. y[k] (k >= 1) is the multiplier of x_k = A x_{k-1} + B u_{k-1} + b.
  Scalar x[N + 1][NX], u[N][NU], y[N + 1][NX], g[kNg], lamg[kNg];
  OcpRowState rows[kRows];  // stage rows at k·NC + i, then the terminal rows at N·NC + i
  // Residuals.
  Scalar rd_x[N + 1][NX], rd_u[N][NU], rd_g[kNg], re[N][NX];
  // Newton step; rcg: complementarity right-hand side of g >= 0.
  Scalar dx[N + 1][NX], du[N][NU], dy[N + 1][NX], dg[kNg], dlamg[kNg], rcg[kNg];
  // Riccati factorisation and one right-hand side.
  Scalar P[N + 1][NX][NX], K[N][NU][NX], L[N][NU][NU];
  Scalar p[N + 1][NX], kff[N][NU], lin_x[N + 1][NX], lin_u[N][NU];
  // Shared slacks: Hgg diagonal, linear term, the LQ solutions Z_j of g_j's column, Schur factor.
  Scalar gdiag[kNg], lin_g[kNg];
  Scalar Zx[kNg][kZ][NX], Zu[kNg][kZ][NU], Zy[kNg][kZ][NX];
  Scalar schur[kNg][kNg];
  // Polish: multipliers of g >= 0, whether g_j = 0 is active.
  Scalar lamg_base[kNg];
  bool g_active[kNg];
  // The interior point's iterate while a polish is tried.
  Scalar saved_x[N + 1][NX], saved_u[N][NU], saved_y[N + 1][NX], saved_g[kNg][2], saved_rows[kRows][2][4];
  // Structure of the dynamics, detected once per solve: per stage the nonzero rows and columns
  // of A_k and the nonzero rows of B_k (index lists, counts in *_count).
  int a_rows[N][NX], a_cols[N][NX], b_rows[N][NX];
  int a_row_count[N], a_col_count[N], b_row_count[N];
  // Per row (index as rows) the indices of its nonzero coefficients: row_nx of them on x_k, then
  // up to row_nz on u_k.
  int row_cols[kRows][NX + NU];
  int row_nx[kRows], row_nz[kRows];
  bool row_equality[kRows];  // a hard row with lower = upper (widened by row())
  Scalar alpha;  // the last step length (the polish reads the last step's rates off it)
  bool has_equality;  // some hard row has lower = upper (the step length rule differs)
  int pairs;  // m: number of complementarity pairs
  // Warm start: the active set of the last optimal solve (modes and multipliers as the polish
  // keeps them), valid while has_warm.
  signed char warm_mode[kRows][2];
  Scalar warm_base[kRows][2];
  bool warm_g_active[kNg];
  Scalar warm_lamg[kNg];
  bool has_warm;
};

// Implementation details, gathered in a class template: only the API above is at namespace scope.
template <int N, int NX, int NU, int NC, int NCN, int NG>
struct OcpInteriorPoint {
  using Problem = Ocp<N, NX, NU, NC, NCN, NG>;
  using Workspace = OcpWorkspace<N, NX, NU, NC, NCN, NG>;
  using Result = OcpResult<N, NX, NU, NC, NCN, NG>;

  static constexpr bool kFloat = sizeof(Scalar) <= 4;
  static constexpr Scalar kEpsilon = kFloat ? Scalar(1.1920929e-07) : Scalar(2.220446049250313e-16);
  static constexpr Scalar kDefaultTolerance = kFloat ? Scalar(1e-5) : Scalar(1e-9);
  static constexpr Scalar kPivot = Scalar(100) * kEpsilon;  // Cholesky pivot ≤ kPivot·scale: singular
  static constexpr Scalar kRegularization = kFloat ? Scalar(3.4526698e-04) : Scalar(1.4901161193847656e-08);
  static constexpr Scalar kFractionToBoundary = Scalar(0.998);  // (0.995: 24 % more iterations on dyn_coupled_hp100)
  static constexpr Scalar kEqualityRelaxation = kFloat ? Scalar(1e-6) : Scalar(1e-11);  // see row()

  static Scalar abs(Scalar v) { return std::fabs(v); }
  static Scalar max(Scalar a, Scalar b) { return a > b ? a : b; }
  static Scalar min(Scalar a, Scalar b) { return a < b ? a : b; }
  static bool finite(Scalar v) { return std::isfinite(v); }
  static bool finite_bound(Scalar v) { return v > -kOcpInfinity && v < kOcpInfinity; }
  static constexpr Scalar side_sign(int s) { return s == 0 ? Scalar(1) : Scalar(-1); }
  static constexpr int rows_at(int k) { return k < N ? NC : NCN; }
  static constexpr int row_index(int k, int i) { return k * NC + i; }  // (k = N: terminal)

  // --- rows -----------------------------------------------------------------------------------
  enum class Kind { kHard, kSoft, kSlack };
  struct Row {
    const Scalar* c;  // NX coefficients on x_k
    const Scalar* d;  // NU coefficients on u_k (nullptr on the terminal rows)
    Scalar bound[2];  // lower, upper
    Scalar penalty;
    int slack;
    Kind kind;
    const int* cols;  // the nonzero coefficients (see structure()): nx on x_k, then nz − nx on u_k
    int nx, nz;
  };
  static Row row(const Problem& qp, const Workspace& ws, int k, int i) {
    Row rw;
    const int r = row_index(k, i);
    if (k < N) {
      rw = {qp.C[k][i], qp.D[k][i], {qp.lower[k][i], qp.upper[k][i]}, qp.penalty[k][i], qp.slack[k][i], Kind::kHard,
            ws.row_cols[r], ws.row_nx[r], ws.row_nz[r]};
    } else {
      rw = {qp.CN[i], nullptr, {qp.lowerN[i], qp.upperN[i]}, qp.penaltyN[i], qp.slackN[i], Kind::kHard,
            ws.row_cols[r], ws.row_nx[r], ws.row_nz[r]};
    }
    rw.kind = rw.slack >= 0 ? Kind::kSlack : (rw.penalty > Scalar(0) ? Kind::kSoft : Kind::kHard);
    // A hard equality (lower = upper) has no interior: both sides' slacks would have to reach
    // rounding level together, and the step is lost there. Its sides move apart by
    // kEqualityRelaxation·(1 + |bound|) each, below the tolerance and well above rounding (as
    // Ipopt's bound_relax_factor does for bounds). structure() finds these rows.
    if (ws.row_equality[r]) {
      const Scalar widen = kEqualityRelaxation * (Scalar(1) + abs(rw.bound[0]));
      rw.bound[0] -= widen;
      rw.bound[1] += widen;
    }
    return rw;
  }
  static bool hard_equality(const Row& rw) {
    return rw.kind == Kind::kHard && finite_bound(rw.bound[0]) && !(rw.bound[0] < rw.bound[1]) && !(rw.bound[0] > rw.bound[1]);
  }
  // Row products over the nonzero coefficients only (the emitted rows have one or two): the same
  // sums as over all coefficients, since the skipped terms are zero.
  static Scalar row_value(const Row& rw, const Scalar* x, const Scalar* u) {
    Scalar s = state_part(rw, x);
    for (int m = rw.nx; m < rw.nz; ++m) s += rw.d[rw.cols[m]] * u[rw.cols[m]];
    return s;
  }
  static Scalar state_part(const Row& rw, const Scalar* x) {
    Scalar s = Scalar(0);
    for (int m = 0; m < rw.nx; ++m) s += rw.c[rw.cols[m]] * x[rw.cols[m]];
    return s;
  }
  // Adds f·(c, d) of the row to (gx, gu).
  static void add_row(const Row& rw, Scalar f, Scalar* gx, Scalar* gu) {
    for (int m = 0; m < rw.nx; ++m) gx[rw.cols[m]] += f * rw.c[rw.cols[m]];
    for (int m = rw.nx; m < rw.nz; ++m) gu[rw.cols[m]] += f * rw.d[rw.cols[m]];
  }
  // The row's relaxation of side s: g_j, v_s or nothing.
  static Scalar relaxation(const Row& rw, const OcpRowState& st, const Workspace& ws, int s) {
    if (rw.kind == Kind::kSlack) return ws.g[rw.slack];
    if (rw.kind == Kind::kSoft) return st.v[s];
    return Scalar(0);
  }

  // --- data checks ----------------------------------------------------------------------------
  template <int M>
  static bool all_finite(const Scalar (&a)[M]) {
    for (int i = 0; i < M; ++i)
      if (!finite(a[i])) return false;
    return true;
  }
  template <int M, int K2>
  static bool all_finite(const Scalar (&a)[M][K2]) {
    for (int i = 0; i < M; ++i)
      if (!all_finite(a[i])) return false;
    return true;
  }
  template <int M, int K2, int K3>
  static bool all_finite(const Scalar (&a)[M][K2][K3]) {
    for (int i = 0; i < M; ++i)
      if (!all_finite(a[i])) return false;
    return true;
  }
  static bool data_valid(const Problem& qp, const Workspace& ws) {
    if (!all_finite(qp.x0) || !all_finite(qp.A) || !all_finite(qp.B) || !all_finite(qp.b) || !all_finite(qp.Q) ||
        !all_finite(qp.S) || !all_finite(qp.R) || !all_finite(qp.q) || !all_finite(qp.r))
      return false;
    for (int j = 0; j < NG; ++j)
      if (!finite(qp.Hg[j]) || !finite(qp.fg[j]) || qp.Hg[j] < Scalar(0)) return false;
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        for (int j = 0; j < NX; ++j)
          if (!finite(rw.c[j])) return false;
        if (rw.d != nullptr)
          for (int j = 0; j < NU; ++j)
            if (!finite(rw.d[j])) return false;
        if (std::isnan(rw.bound[0]) || std::isnan(rw.bound[1])) return false;
        if (!finite(rw.penalty) || rw.penalty < Scalar(0) || rw.slack < -1 || rw.slack >= NG) return false;
        if (rw.slack >= 0 && rw.penalty > Scalar(0)) return false;
      }
    }
    return true;
  }
  // Hard rows that no input can satisfy: lower > upper, or a stage-0 row without inputs that x₀
  // violates.
  static bool trivially_infeasible(const Problem& qp, const Workspace& ws, Scalar tol) {
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        if (rw.kind != Kind::kHard) continue;
        const bool lo = finite_bound(rw.bound[0]), up = finite_bound(rw.bound[1]);
        if (lo && up && rw.bound[0] > rw.bound[1]) return true;
        if (k != 0) continue;
        if (rw.nz > rw.nx) continue;  // (a row with inputs)
        const Scalar value = state_part(rw, qp.x0);
        const Scalar slackness = tol * (Scalar(1) + abs(value));
        if ((lo && value < rw.bound[0] - slackness - tol * abs(rw.bound[0])) ||
            (up && value > rw.bound[1] + slackness + tol * abs(rw.bound[1])))
          return true;
      }
    }
    return false;
  }

  // --- residuals ------------------------------------------------------------------------------
  struct Measures {
    Scalar primal = Scalar(0), primal_scale = Scalar(0);
    Scalar dual = Scalar(0), dual_scale = Scalar(0);
    Scalar mu = Scalar(0), gap_sum = Scalar(0);  // tᵀλ/m, tᵀλ
    Scalar objective = Scalar(0);                 // J at the iterate (the soft rows with v)
    Scalar farkas = Scalar(0), farkas_gap = Scalar(0), z_size = Scalar(0);  // ‖W‖∞, γ, ‖z‖∞
    bool finite = true;
  };
  static void track(Scalar& m, Scalar v) { m = max(m, abs(v)); }

  // r_d, r_e, r_p at the current point, with the sizes of their terms and the certificate data.
  // kStepOnly: only what a step and the polish's stopping test read (r_d, r_e, r_p and the primal
  // and dual measures with their scales); the objective, the gap, μ and the certificate's terms
  // stay zero. Every iteration of the method of multipliers (the warm start's and the polish's)
  // evaluates the residuals and reads only those; so do the initial point and a restored iterate.
  template <bool kStepOnly = false>
  static Measures residuals(const Problem& qp, Workspace& ws) {
    constexpr bool kAll = !kStepOnly;
    Measures ms;
    Scalar gsum = Scalar(0);  // Σ tλ
    // Per-component accumulators of the stage loops (independent chains; reduced at the end).
    Scalar lane_p[NX] = {}, lane_ps[NX] = {}, lane_d[NX] = {}, lane_ds[NX] = {}, lane_f[NX] = {}, lane_z[NX] = {};
    Scalar lane_obj[NX] = {}, lane_fg[NX] = {};
    Scalar side_sum[Workspace::kNg] = {};  // Σλ of the sides of each g_j
    for (int j = 0; j < NG; ++j) {
      const Scalar hg = qp.Hg[j] * ws.g[j];
      ws.rd_g[j] = hg + qp.fg[j] - ws.lamg[j];
      track(ms.dual_scale, hg);
      track(ms.dual_scale, qp.fg[j]);
      track(ms.dual_scale, ws.lamg[j]);
      if constexpr (kAll) {
        ms.objective += ws.g[j] * (Scalar(0.5) * hg + qp.fg[j]);
        track(ms.z_size, ws.g[j]);
        gsum += ws.g[j] * ws.lamg[j];
      }
    }
    for (int k = 0; k <= N; ++k) {
      const Scalar* xk = ws.x[k];
      const Scalar* uk = k < N ? ws.u[k] : ws.x[k];  // (terminal rows read no input)
      Scalar gx[NX] = {}, gu[NU] = {};  // Gᵀλ of the stage's rows
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        const Scalar value = row_value(rw, xk, uk);
        const Scalar constant = kAll && k == 0 ? state_part(rw, xk) : Scalar(0);  // C x₀: data at stage 0
        Scalar net = Scalar(0);
        // The row's largest |r_p| and |term|, folded into the measures once per row (a max is
        // exact in any order; a chain of them through every side would be latency bound).
        Scalar row_primal = Scalar(0), row_scale = Scalar(0);
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          const Scalar sg = side_sign(s);
          const Scalar extra = relaxation(rw, st, ws, s);
          st.rp[s] = sg * (value - rw.bound[s]) + extra - st.t[s];
          row_primal = max(row_primal, abs(st.rp[s]));
          row_scale = max(row_scale, max(max(abs(value), abs(rw.bound[s])), max(abs(st.t[s]), abs(extra))));
          net += sg * st.lam[s];
          if constexpr (kAll) {
            gsum += st.t[s] * st.lam[s];
            ms.farkas_gap += st.lam[s] * sg * (rw.bound[s] - constant);
          }
          if (rw.kind == Kind::kSlack) side_sum[rw.slack] += st.lam[s];
          if (rw.kind == Kind::kSoft) {
            const Scalar rdv = rw.penalty - st.lam[s] - st.lamv[s];
            track(ms.dual, rdv);
            track(ms.dual_scale, rw.penalty);
            track(ms.dual_scale, st.lam[s]);
            track(ms.dual_scale, st.lamv[s]);
            if constexpr (kAll) {
              track(ms.farkas, st.lam[s] + st.lamv[s]);
              track(ms.z_size, st.v[s]);
              gsum += st.v[s] * st.lamv[s];
              ms.objective += rw.penalty * st.v[s];
            }
          }
        }
        ms.primal = max(ms.primal, row_primal);
        ms.primal_scale = max(ms.primal_scale, row_scale);
        add_row(rw, net, gx, gu);
      }
      Scalar ay[NX] = {};  // A_k'y_{k+1}
      if (k < N) {
        const Scalar* yn = ws.y[k + 1];
        Scalar axs[NX] = {};  // A x + B u over the nonzero columns of A and rows of B
        for (int m = 0; m < ws.a_col_count[k]; ++m) {
          const int j = ws.a_cols[k][m];
          const Scalar xj = xk[j];
          for (int i = 0; i < NX; ++i) axs[i] += qp.A[k][i][j] * xj;
        }
        Scalar e0[NX];  // the dynamics' constant part (A x₀ + b at stage 0)
        for (int i = 0; i < NX; ++i) e0[i] = qp.b[k][i] + (k == 0 ? axs[i] : Scalar(0));
        for (int m = 0; m < ws.b_row_count[k]; ++m) {
          const int i = ws.b_rows[k][m];
          for (int j = 0; j < NU; ++j) axs[i] += qp.B[k][i][j] * uk[j];
        }
        for (int m = 0; m < ws.a_row_count[k]; ++m) {
          const int l = ws.a_rows[k][m];
          const Scalar yl = yn[l];
          for (int i = 0; i < NX; ++i) ay[i] += qp.A[k][l][i] * yl;
        }
        for (int i = 0; i < NX; ++i) {  // dynamics
          const Scalar ax = axs[i];
          ws.re[k][i] = ax + qp.b[k][i] - ws.x[k + 1][i];
          lane_p[i] = max(lane_p[i], abs(ws.re[k][i]));
          lane_ps[i] = max(lane_ps[i], max(max(abs(ax), abs(qp.b[k][i])), abs(ws.x[k + 1][i])));
          if constexpr (kAll) lane_fg[i] += yn[i] * e0[i];
        }
        // R u, S x, B'y (over B's nonzero rows): the NU sums side by side, each in index order.
        Scalar ru[NU] = {}, sx[NU] = {}, by[NU] = {};
        for (int j = 0; j < NU; ++j)
          for (int a = 0; a < NU; ++a) ru[a] += qp.R[k][a][j] * uk[j];
        for (int j = 0; j < NX; ++j)
          for (int a = 0; a < NU; ++a) sx[a] += qp.S[k][a][j] * xk[j];
        for (int m = 0; m < ws.b_row_count[k]; ++m) {
          const int j = ws.b_rows[k][m];
          for (int a = 0; a < NU; ++a) by[a] += qp.B[k][j][a] * yn[j];
        }
        for (int a = 0; a < NU; ++a) {  // r_d of u_k
          const Scalar hz = ru[a] + sx[a], ey = by[a];
          ws.rd_u[k][a] = hz + qp.r[k][a] + ey - gu[a];
          track(ms.dual, ws.rd_u[k][a]);
          track(ms.dual_scale, hz);
          track(ms.dual_scale, qp.r[k][a]);
          track(ms.dual_scale, ey);
          track(ms.dual_scale, gu[a]);
          if constexpr (kAll) {
            ms.objective += uk[a] * (Scalar(0.5) * ru[a] + sx[a] + qp.r[k][a]);  // (u'Sx counted here)
            track(ms.farkas, gu[a] - ey);
            track(ms.z_size, uk[a]);
          }
        }
      }
      Scalar qxs[NX] = {};  // Q x, the NX sums side by side
      for (int j = 0; j < NX; ++j) {
        const Scalar xj = xk[j];
        for (int i = 0; i < NX; ++i) qxs[i] += qp.Q[k][i][j] * xj;
      }
      for (int i = 0; i < NX; ++i) {  // objective, r_d of x_k (k >= 1)
        const Scalar qx = qxs[i];
        if constexpr (kAll) lane_obj[i] += xk[i] * (Scalar(0.5) * qx + qp.q[k][i]);
        if (k == 0) continue;
        {
          Scalar hz = qx, ey = ay[i] - ws.y[k][i];
          if (k < N)
            for (int a = 0; a < NU; ++a) hz += qp.S[k][a][i] * uk[a];
          ws.rd_x[k][i] = hz + qp.q[k][i] + ey - gx[i];
          lane_d[i] = max(lane_d[i], abs(ws.rd_x[k][i]));
          lane_ds[i] = max(lane_ds[i], max(max(abs(hz), abs(qp.q[k][i])), max(abs(ey), abs(gx[i]))));
          if constexpr (kAll) {
            lane_f[i] = max(lane_f[i], abs(gx[i] - ey));
            lane_z[i] = max(lane_z[i], abs(xk[i]));
          }
        }
      }
    }
    for (int i = 0; i < NX; ++i) {
      ms.primal = max(ms.primal, lane_p[i]);
      ms.primal_scale = max(ms.primal_scale, lane_ps[i]);
      ms.dual = max(ms.dual, lane_d[i]);
      ms.dual_scale = max(ms.dual_scale, lane_ds[i]);
      ms.farkas = max(ms.farkas, lane_f[i]);
      ms.z_size = max(ms.z_size, lane_z[i]);
      ms.objective += lane_obj[i];
      ms.farkas_gap += lane_fg[i];
    }
    for (int j = 0; j < NG; ++j) {
      ws.rd_g[j] -= side_sum[j];
      track(ms.dual, ws.rd_g[j]);
      if constexpr (kAll) track(ms.farkas, qp.Hg[j] * ws.g[j] + qp.fg[j] - ws.rd_g[j]);  // Σλ of g_j's sides + λ_g
    }
    ms.gap_sum = gsum;
    ms.mu = ws.pairs > 0 ? gsum / Scalar(ws.pairs) : Scalar(0);
    ms.finite = finite(ms.primal) && finite(ms.dual) && finite(ms.mu) && finite(ms.farkas) && finite(ms.farkas_gap);
    return ms;
  }
  // The three tests of TERMINATION.
  static bool primal_holds(const Measures& ms, Scalar tol) { return ms.primal <= tol * (Scalar(1) + ms.primal_scale); }
  static bool dual_holds(const Measures& ms, Scalar tol) { return ms.dual <= tol * (Scalar(1) + ms.dual_scale); }
  static bool gap_holds(const Measures& ms, Scalar tol) { return ms.gap_sum <= tol * (Scalar(1) + abs(ms.objective)); }
  static bool feasible(const Measures& ms, Scalar tol) { return primal_holds(ms, tol) && dual_holds(ms, tol); }
  static bool converged(const Measures& ms, Scalar tol) { return feasible(ms, tol) && gap_holds(ms, tol); }
  static bool infeasible(const Measures& ms, Scalar tol) {
    return !primal_holds(ms, tol) && ms.farkas_gap > Scalar(0) &&
           ms.farkas <= tol * ms.farkas_gap / (Scalar(1) + ms.z_size);
  }

  // --- factorisation --------------------------------------------------------------------------

  // Barrier weights: each row's d and coupling φ, and the diagonal of Hgg.
  static void weights(const Problem& qp, Workspace& ws) {
    Scalar gdiag[Workspace::kNg];  // (sums in local variables: no store-to-load chain through ws)
    for (int j = 0; j < NG; ++j) gdiag[j] = qp.Hg[j] + ws.lamg[j] / ws.g[j];
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        Scalar weight = Scalar(0), coupling = Scalar(0);
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          const Scalar sig = st.lam[s] / st.t[s];
          if (rw.kind == Kind::kSoft) {
            const Scalar sig_v = st.lamv[s] / st.v[s];
            weight += sig * sig_v / (sig + sig_v);
          } else {
            weight += sig;
          }
          if (rw.kind == Kind::kSlack) {
            coupling += side_sign(s) * sig;
            gdiag[rw.slack] += sig;
          }
        }
        st.weight = weight;
        st.coupling = coupling;
      }
    }
    for (int j = 0; j < NG; ++j) ws.gdiag[j] = gdiag[j];
  }

  template <int M, int K2>
  static void copy(const Scalar (&from)[M][K2], Scalar (&to)[M][K2]) {
    for (int i = 0; i < M; ++i)
      for (int j = 0; j < K2; ++j) to[i][j] = from[i][j];
  }
  // m += w·c cᵀ for the row's coefficients c on x, over its nonzeros.
  static void add_weighted_outer(Scalar w, const Row& rw, Scalar (&m)[NX][NX]) {
    if (!(w > Scalar(0))) return;
    for (int a = 0; a < rw.nx; ++a) {
      const int i = rw.cols[a];
      const Scalar wc = w * rw.c[i];
      for (int b = 0; b < rw.nx; ++b) m[i][rw.cols[b]] += wc * rw.c[rw.cols[b]];
    }
  }

  // Cholesky factor of the NU×NU matrix M (lower triangle of L); a pivot that is not positive is
  // regularised (see the header). False if M has no positive diagonal or is not finite.
  template <int M>
  static bool cholesky(const Scalar (&m)[M][M], Scalar (&l)[M][M], bool regularise) {
    Scalar scale = Scalar(0);
    for (int i = 0; i < M; ++i) scale = max(scale, m[i][i]);
    if (!(scale > Scalar(0)) || !finite(scale)) return false;
    for (int j = 0; j < M; ++j) {
      Scalar pivot = m[j][j];
      for (int c = 0; c < j; ++c) pivot -= l[j][c] * l[j][c];
      if (!(pivot > kPivot * scale)) {
        if (!regularise || !finite(pivot)) return false;
        pivot = kRegularization * scale;
      }
      const Scalar diag = std::sqrt(pivot);
      l[j][j] = diag;
      for (int i = j + 1; i < M; ++i) {
        Scalar v = m[i][j];
        for (int c = 0; c < j; ++c) v -= l[i][c] * l[j][c];
        l[i][j] = v / diag;
      }
      for (int i = 0; i < j; ++i) l[i][j] = Scalar(0);
    }
    return true;
  }
  // v ← (L Lᵀ)⁻¹ v.
  template <int M>
  static void cholesky_solve(const Scalar (&l)[M][M], Scalar* v) {
    for (int i = 0; i < M; ++i) {
      for (int c = 0; c < i; ++c) v[i] -= l[i][c] * v[c];
      v[i] /= l[i][i];
    }
    for (int i = M - 1; i >= 0; --i) {
      for (int c = i + 1; c < M; ++c) v[i] -= l[c][i] * v[c];
      v[i] /= l[i][i];
    }
  }

  static bool nonzero(Scalar v) { return !(abs(v) <= Scalar(0)); }  // (NaN too: data_valid rejects it)

  // The nonzero rows and columns of every A_k, the nonzero rows of every B_k and the nonzero
  // coefficients of every row; whether some hard row is an equality.
  static void structure(const Problem& qp, Workspace& ws) {
    ws.has_equality = false;
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const int r = row_index(k, i);
        const Scalar* c = k < N ? qp.C[k][i] : qp.CN[i];
        int n = 0;
        for (int j = 0; j < NX; ++j)
          if (nonzero(c[j])) ws.row_cols[r][n++] = j;
        ws.row_nx[r] = n;
        if (k < N)
          for (int j = 0; j < NU; ++j)
            if (nonzero(qp.D[k][i][j])) ws.row_cols[r][n++] = j;
        ws.row_nz[r] = n;
        ws.row_equality[r] = false;
        ws.row_equality[r] = hard_equality(row(qp, ws, k, i));
        ws.has_equality = ws.has_equality || ws.row_equality[r];
      }
    }
    for (int k = 0; k < N; ++k) {
      int na = 0, nc = 0, nb = 0;
      for (int i = 0; i < NX; ++i) {
        bool row_a = false, col_a = false, row_b = false;
        for (int j = 0; j < NX; ++j) {
          row_a = row_a || qp.A[k][i][j] > Scalar(0) || qp.A[k][i][j] < Scalar(0);
          col_a = col_a || qp.A[k][j][i] > Scalar(0) || qp.A[k][j][i] < Scalar(0);
        }
        for (int j = 0; j < NU; ++j) row_b = row_b || qp.B[k][i][j] > Scalar(0) || qp.B[k][i][j] < Scalar(0);
        if (row_a) ws.a_rows[k][na++] = i;
        if (col_a) ws.a_cols[k][nc++] = i;
        if (row_b) ws.b_rows[k][nb++] = i;
      }
      ws.a_row_count[k] = na;
      ws.a_col_count[k] = nc;
      ws.b_row_count[k] = nb;
    }
  }

  // Riccati factorisation of the LQ system with the barrier weights.
  static bool factorize(const Problem& qp, Workspace& ws) {
    // Everything a stage computes is in local arrays (the compiler then knows that nothing
    // aliases and keeps rows in registers); P_{k+1} is carried from stage to stage in `p`.
    Scalar p[NX][NX];
    for (int i = 0; i < NX; ++i)  // P_N = Q_N + C_N'diag(d)C_N
      for (int j = 0; j < NX; ++j) p[i][j] = qp.Q[N][i][j];
    for (int r = 0; r < NCN; ++r) add_weighted_outer(ws.rows[row_index(N, r)].weight, row(qp, ws, N, r), p);
    for (int i = 0; i < NX; ++i)  // (exactly symmetric, as every P_k: the LQ solve reads P by rows for columns)
      for (int j = 0; j < i; ++j) p[i][j] = p[j][i] = Scalar(0.5) * (p[i][j] + p[j][i]);
    copy(p, ws.P[N]);
    for (int k = N - 1; k >= 0; --k) {
      Scalar a[NX][NX], bm[NX][NU];
      copy(qp.A[k], a);
      copy(qp.B[k], bm);
      // P_{k+1}A, P_{k+1}B over the nonzero rows of A and B (the zero blocks of A, B: the
      // carried inputs' rows and columns of the emitted problems, B = 0 on held stages).
      const int na = ws.a_row_count[k], nb = ws.b_row_count[k], nca = ws.a_col_count[k];
      const int* arows = ws.a_rows[k];
      const int* brows = ws.b_rows[k];
      const int* acols = ws.a_cols[k];
      Scalar pa[NX][NX], pb[NX][NU];
      for (int i = 0; i < NX; ++i) {
        Scalar ra[NX] = {}, rb[NU] = {};
        for (int m = 0; m < na; ++m) {
          const int l = arows[m];
          const Scalar pil = p[i][l];
          for (int j = 0; j < NX; ++j) ra[j] += pil * a[l][j];
        }
        for (int m = 0; m < nb; ++m) {
          const int l = brows[m];
          const Scalar pil = p[i][l];
          for (int j = 0; j < NU; ++j) rb[j] += pil * bm[l][j];
        }
        for (int j = 0; j < NX; ++j) pa[i][j] = ra[j];
        for (int j = 0; j < NU; ++j) pb[i][j] = rb[j];
      }
      Scalar re[NU][NU], se[NU][NX];  // Re = R + B'PB + D'dD, Se = S + B'PA + D'dC
      for (int i = 0; i < NU; ++i) {
        Scalar rr[NU], rs[NX];
        for (int j = 0; j < NU; ++j) rr[j] = qp.R[k][i][j];
        for (int j = 0; j < NX; ++j) rs[j] = qp.S[k][i][j];
        for (int m = 0; m < nb; ++m) {
          const int l = brows[m];
          const Scalar bli = bm[l][i];
          for (int j = 0; j < NU; ++j) rr[j] += bli * pb[l][j];
          for (int j = 0; j < NX; ++j) rs[j] += bli * pa[l][j];
        }
        for (int j = 0; j < NU; ++j) re[i][j] = rr[j];
        for (int j = 0; j < NX; ++j) se[i][j] = rs[j];
      }
      for (int r = 0; r < NC; ++r) {
        const Scalar w = ws.rows[row_index(k, r)].weight;
        if (!(w > Scalar(0))) continue;  // (a row without finite sides)
        const Row rw = row(qp, ws, k, r);
        for (int ma = rw.nx; ma < rw.nz; ++ma) {
          const int i = rw.cols[ma];
          const Scalar wd = w * rw.d[i];
          for (int mb = rw.nx; mb < rw.nz; ++mb) re[i][rw.cols[mb]] += wd * rw.d[rw.cols[mb]];
          for (int mb = 0; mb < rw.nx; ++mb) se[i][rw.cols[mb]] += wd * rw.c[rw.cols[mb]];
        }
      }
      Scalar lk[NU][NU];
      if (!cholesky(re, lk, true)) return false;
      copy(lk, ws.L[k]);
      if (k == 0) break;  // Δx₀ = 0: neither K₀ nor P₀ is used
      // Y = L⁻¹Se (rows), K = −L⁻ᵀY.
      Scalar y[NU][NX], kk[NU][NX];
      for (int i = 0; i < NU; ++i) {
        for (int j = 0; j < NX; ++j) y[i][j] = se[i][j];
        for (int c = 0; c < i; ++c)
          for (int j = 0; j < NX; ++j) y[i][j] -= lk[i][c] * y[c][j];
        const Scalar inv = Scalar(1) / lk[i][i];
        for (int j = 0; j < NX; ++j) y[i][j] *= inv;
      }
      for (int i = NU - 1; i >= 0; --i) {
        for (int j = 0; j < NX; ++j) kk[i][j] = -y[i][j];
        for (int c = i + 1; c < NU; ++c)
          for (int j = 0; j < NX; ++j) kk[i][j] -= lk[c][i] * kk[c][j];
        const Scalar inv = Scalar(1) / lk[i][i];
        for (int j = 0; j < NX; ++j) kk[i][j] *= inv;
      }
      copy(kk, ws.K[k]);
      // P_k = Q + C'dC + A'PA − Y'Y
      Scalar pn[NX][NX];
      bool column[NX] = {};  // A'PA has nonzero rows only at A's nonzero columns
      for (int m = 0; m < nca; ++m) column[acols[m]] = true;
      for (int i = 0; i < NX; ++i) {  // row by row, accumulated in a local row
        Scalar acc[NX];
        for (int j = 0; j < NX; ++j) acc[j] = qp.Q[k][i][j];
        if (column[i]) {
          for (int m = 0; m < na; ++m) {
            const int l = arows[m];
            const Scalar ali = a[l][i];
            for (int j = 0; j < NX; ++j) acc[j] += ali * pa[l][j];
          }
        }
        for (int l = 0; l < NU; ++l) {
          const Scalar yli = y[l][i];
          for (int j = 0; j < NX; ++j) acc[j] -= yli * y[l][j];
        }
        for (int j = 0; j < NX; ++j) pn[i][j] = acc[j];
      }
      for (int r = 0; r < NC; ++r) add_weighted_outer(ws.rows[row_index(k, r)].weight, row(qp, ws, k, r), pn);
      for (int i = 0; i < NX; ++i)  // A'PA is symmetric only up to rounding
        for (int j = 0; j < NX; ++j) p[i][j] = Scalar(0.5) * (pn[i][j] + pn[j][i]);
      copy(p, ws.P[k]);
    }
    if constexpr (NG > 0) return factorize_slacks(qp, ws);
    return true;
  }

  // The LQ solve for the linear terms lin_x, lin_u (and the dynamics residual re as offsets, or
  // none), into dx, du, dy.
  static void lq_solve(const Problem& qp, Workspace& ws, bool offsets, bool costates = true) {
    // Stage vectors in local arrays (no aliasing with the data: they stay in registers); the
    // products with P by its rows, which are its columns (P is symmetric exactly), so that the NX
    // sums run side by side, each in the order of the row-wise sum.
    Scalar p[NX];  // p_{k+1}
    for (int i = 0; i < NX; ++i) p[i] = ws.p[N][i] = ws.lin_x[N][i];
    for (int k = N - 1; k >= 0; --k) {
      const Scalar(&pk1)[NX][NX] = ws.P[k + 1];
      Scalar h[NX];  // P b̃ + p
      for (int i = 0; i < NX; ++i) h[i] = p[i];
      if (offsets) {
        for (int j = 0; j < NX; ++j) {
          const Scalar rj = ws.re[k][j];
          for (int i = 0; i < NX; ++i) h[i] += pk1[j][i] * rj;
        }
      }
      Scalar le[NU];  // ℓu + B'h
      for (int a = 0; a < NU; ++a) le[a] = ws.lin_u[k][a];
      for (int m = 0; m < ws.b_row_count[k]; ++m) {
        const int l = ws.b_rows[k][m];
        for (int a = 0; a < NU; ++a) le[a] += qp.B[k][l][a] * h[l];
      }
      Scalar kf[NU];
      for (int a = 0; a < NU; ++a) kf[a] = -le[a];
      cholesky_solve(ws.L[k], kf);
      for (int a = 0; a < NU; ++a) ws.kff[k][a] = kf[a];
      if (k == 0) break;
      for (int i = 0; i < NX; ++i) p[i] = ws.lin_x[k][i];
      for (int m = 0; m < ws.a_row_count[k]; ++m) {
        const int l = ws.a_rows[k][m];
        const Scalar hl = h[l];
        for (int i = 0; i < NX; ++i) p[i] += qp.A[k][l][i] * hl;
      }
      for (int a = 0; a < NU; ++a) {
        const Scalar la = le[a];
        for (int i = 0; i < NX; ++i) p[i] += ws.K[k][a][i] * la;
      }
      for (int i = 0; i < NX; ++i) ws.p[k][i] = p[i];
    }
    Scalar x[NX];  // Δx_k
    for (int i = 0; i < NX; ++i) x[i] = ws.dx[0][i] = ws.dy[0][i] = Scalar(0);
    for (int k = 0; k < N; ++k) {
      Scalar u[NU];
      for (int a = 0; a < NU; ++a) u[a] = ws.kff[k][a];
      if (k > 0) {
        for (int j = 0; j < NX; ++j) {
          const Scalar xj = x[j];
          for (int a = 0; a < NU; ++a) u[a] += ws.K[k][a][j] * xj;
        }
      }
      Scalar xn[NX];
      for (int i = 0; i < NX; ++i) xn[i] = offsets ? ws.re[k][i] : Scalar(0);
      for (int m = 0; m < ws.a_col_count[k]; ++m) {  // A x by columns, B u
        const int j = ws.a_cols[k][m];
        const Scalar xj = x[j];
        for (int i = 0; i < NX; ++i) xn[i] += qp.A[k][i][j] * xj;
      }
      for (int m = 0; m < ws.b_row_count[k]; ++m) {
        const int i = ws.b_rows[k][m];
        for (int a = 0; a < NU; ++a) xn[i] += qp.B[k][i][a] * u[a];
      }
      for (int a = 0; a < NU; ++a) ws.du[k][a] = u[a];
      for (int i = 0; i < NX; ++i) x[i] = ws.dx[k + 1][i] = xn[i];
      if (!costates) continue;  // (the predictor's Δy is not used)
      Scalar yn[NX];
      for (int i = 0; i < NX; ++i) yn[i] = ws.p[k + 1][i];
      for (int j = 0; j < NX; ++j) {
        const Scalar xj = xn[j];
        for (int i = 0; i < NX; ++i) yn[i] += ws.P[k + 1][j][i] * xj;
      }
      for (int i = 0; i < NX; ++i) ws.dy[k + 1][i] = yn[i];
    }
  }

  // Fᵢᵀ(dx, du): Σ over the rows of gᵢ of φ·(row value of the step) for every i, into out.
  static void coupling_products(const Problem& qp, const Workspace& ws, Scalar* out) {
    Scalar sum[Workspace::kNg] = {};  // (local: out may alias nothing, the compiler cannot know)
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        if (rw.kind != Kind::kSlack) continue;
        sum[rw.slack] += ws.rows[row_index(k, i)].coupling * row_value(rw, ws.dx[k], k < N ? ws.du[k] : ws.dx[k]);
      }
    }
    for (int i = 0; i < NG; ++i) out[i] = sum[i];
  }

  // The columns Z_j = LQ solution for g_j's coupling column, and the Schur complement's Cholesky.
  static bool factorize_slacks(const Problem& qp, Workspace& ws) {
    Scalar m[Workspace::kNg][Workspace::kNg] = {};
    for (int j = 0; j < NG; ++j) {
      for (int k = 0; k <= N; ++k) {
        for (int i = 0; i < NX; ++i) ws.lin_x[k][i] = Scalar(0);
        if (k < N)
          for (int a = 0; a < NU; ++a) ws.lin_u[k][a] = Scalar(0);
        for (int i = 0; i < rows_at(k); ++i) {
          const Row rw = row(qp, ws, k, i);
          if (rw.kind == Kind::kSlack && rw.slack == j)
            add_row(rw, ws.rows[row_index(k, i)].coupling, ws.lin_x[k], k < N ? ws.lin_u[k] : nullptr);
        }
      }
      lq_solve(qp, ws, false);
      for (int k = 0; k <= N; ++k) {
        for (int i = 0; i < NX; ++i) {
          ws.Zx[j][k][i] = ws.dx[k][i];
          ws.Zy[j][k][i] = ws.dy[k][i];
        }
        if (k < N)
          for (int a = 0; a < NU; ++a) ws.Zu[j][k][a] = ws.du[k][a];
      }
      Scalar col[Workspace::kNg];
      coupling_products(qp, ws, col);
      for (int i = 0; i < NG; ++i) m[i][j] = col[i] + (i == j ? ws.gdiag[i] : Scalar(0));
    }
    for (int i = 0; i < NG; ++i)
      for (int j = i + 1; j < NG; ++j) m[i][j] = m[j][i] = Scalar(0.5) * (m[i][j] + m[j][i]);
    return cholesky(m, ws.schur, false);
  }

  // --- Newton step ----------------------------------------------------------------------------

  // The soft side's Newton quantities (see the header): Σ_s, ρ_v, Σ_s + Σ_v.
  struct SoftSide {
    Scalar sig, rho_v, den;
  };
  static SoftSide soft_side(const Row& rw, const OcpRowState& st, int s) {
    const Scalar sig = st.lam[s] / st.t[s], sig_v = st.lamv[s] / st.v[s];
    const Scalar w_s = (st.rc[s] + st.lam[s] * st.rp[s]) / st.t[s], w_v = st.rcv[s] / st.v[s];
    return {sig, -(rw.penalty - st.lam[s] - st.lamv[s]) - w_s - w_v, sig + sig_v};
  }

  // The complementarity right-hand sides r_c = tλ − σμ (predictor with σμ = 0, or the centring
  // step) or tλ + ΔtΔλ − σμ (corrector, with the predictor's step still in the step arrays), and
  // the linear terms of the LQ system, r_d + Gᵀw (rows eliminated), and of g.
  static void linear_terms(const Problem& qp, Workspace& ws, bool corrector, Scalar sigma_mu) {
    Scalar side_sum[Workspace::kNg] = {};  // Σw of the sides of each g_j
    for (int j = 0; j < NG; ++j) {
      ws.rcg[j] = ws.g[j] * ws.lamg[j] + (corrector ? ws.dg[j] * ws.dlamg[j] - sigma_mu : -sigma_mu);
      ws.lin_g[j] = ws.rd_g[j] + ws.rcg[j] / ws.g[j];
    }
    for (int k = 0; k <= N; ++k) {
      Scalar* lx = ws.lin_x[k];
      Scalar* lu = k < N ? ws.lin_u[k] : nullptr;
      for (int i = 0; i < NX; ++i) lx[i] = k >= 1 ? ws.rd_x[k][i] : Scalar(0);
      if (k < N)
        for (int a = 0; a < NU; ++a) lu[a] = ws.rd_u[k][a];
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        Scalar e = Scalar(0);
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          st.rc[s] = st.t[s] * st.lam[s] + (corrector ? st.dt[s] * st.dlam[s] - sigma_mu : -sigma_mu);
          if (rw.kind == Kind::kSoft)
            st.rcv[s] = st.v[s] * st.lamv[s] + (corrector ? st.dv[s] * st.dlamv[s] - sigma_mu : -sigma_mu);
          Scalar w = (st.rc[s] + st.lam[s] * st.rp[s]) / st.t[s];
          if (rw.kind == Kind::kSoft) {
            const SoftSide ss = soft_side(rw, st, s);
            w += ss.sig * ss.rho_v / ss.den;
          }
          if (rw.kind == Kind::kSlack) side_sum[rw.slack] += w;
          e += side_sign(s) * w;
        }
        add_row(rw, e, lx, lu);
      }
    }
    for (int j = 0; j < NG; ++j) ws.lin_g[j] += side_sum[j];
  }

  // Largest α ∈ (0, 1] with value + α·step ≥ 0 so far: lowered to −value/step.
  static void limit(Scalar& alpha, Scalar value, Scalar step) {
    if (step < Scalar(0) && value < -alpha * step) alpha = -value / step;
  }

  // One Newton solve (predictor, or corrector with σμ): Δz, Δy (LQ + Schur complement), then every
  // pair's step, and the largest α ∈ (0, 1] that keeps every pair ≥ 0. False if not finite.
  static bool newton_step(const Problem& qp, Workspace& ws, bool corrector, Scalar sigma_mu, Scalar& alpha,
                          bool costates = true) {
    linear_terms(qp, ws, corrector, sigma_mu);
    reduced_solve(qp, ws, costates);
    for (int j = 0; j < NG; ++j) ws.dlamg[j] = -(ws.rcg[j] + ws.lamg[j] * ws.dg[j]) / ws.g[j];
    return pair_steps(qp, ws, alpha, costates);
  }

  // The reduced Newton system for the linear terms lin_x, lin_u, lin_g and the dynamics offsets
  // re: Δz, Δy by the LQ solve, Δg by the Schur complement.
  static void reduced_solve(const Problem& qp, Workspace& ws, bool costates = true) {
    lq_solve(qp, ws, true, costates);
    if constexpr (NG > 0) {
      Scalar fz[Workspace::kNg];
      coupling_products(qp, ws, fz);
      for (int j = 0; j < NG; ++j) ws.dg[j] = -(ws.lin_g[j] + fz[j]);
      cholesky_solve(ws.schur, ws.dg);
      for (int j = 0; j < NG; ++j) {
        const Scalar dgj = ws.dg[j];
        for (int k = 0; k <= N; ++k) {
          for (int i = 0; i < NX; ++i) {
            ws.dx[k][i] += dgj * ws.Zx[j][k][i];
            if (costates) ws.dy[k][i] += dgj * ws.Zy[j][k][i];
          }
          if (k < N)
            for (int a = 0; a < NU; ++a) ws.du[k][a] += dgj * ws.Zu[j][k][a];
        }
      }
    }
  }

  // Every pair's step from Δz, and the largest α ∈ (0, 1] that keeps every pair ≥ 0.
  static bool pair_steps(const Problem& qp, Workspace& ws, Scalar& alpha, bool costates) {
    alpha = Scalar(1);
    for (int j = 0; j < NG; ++j) {
      limit(alpha, ws.g[j], ws.dg[j]);
      limit(alpha, ws.lamg[j], ws.dlamg[j]);
    }
    Scalar size = Scalar(0);
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        const Scalar dvalue = row_value(rw, ws.dx[k], k < N ? ws.du[k] : ws.dx[k]);
        Scalar row_size = Scalar(0);  // (folded into size once per row, as in residuals())
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          const Scalar sg = side_sign(s);
          Scalar dt = sg * dvalue + st.rp[s];
          if (rw.kind == Kind::kSlack) dt += ws.dg[rw.slack];
          if (rw.kind == Kind::kSoft) {
            const SoftSide ss = soft_side(rw, st, s);
            st.dv[s] = (ss.rho_v - ss.sig * sg * dvalue) / ss.den;
            st.dlamv[s] = -(st.rcv[s] + st.lamv[s] * st.dv[s]) / st.v[s];
            dt += st.dv[s];
            track(row_size, st.dlamv[s]);
            limit(alpha, st.v[s], st.dv[s]);
            limit(alpha, st.lamv[s], st.dlamv[s]);
          }
          st.dt[s] = dt;
          st.dlam[s] = -(st.rc[s] + st.lam[s] * dt) / st.t[s];
          track(row_size, st.dlam[s]);
          limit(alpha, st.t[s], dt);
          limit(alpha, st.lam[s], st.dlam[s]);
        }
        size = max(size, row_size);
      }
    }
    Scalar lane[NX] = {};  // (a finiteness test only: per-component sums, not one chain)
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < NX; ++i) lane[i] += abs(ws.dx[k][i]) + (costates ? abs(ws.dy[k][i]) : Scalar(0));
    for (int i = 0; i < NX; ++i) size += lane[i];
    for (int j = 0; j < NG; ++j) size += abs(ws.dg[j]) + abs(ws.dlamg[j]);
    return finite(size);
  }

  // (t + αΔt)ᵀ(λ + αΔλ)/m.
  static Scalar trial_mu(const Problem& qp, const Workspace& ws, Scalar alpha) {
    Scalar sum = Scalar(0);
    for (int j = 0; j < NG; ++j) sum += (ws.g[j] + alpha * ws.dg[j]) * (ws.lamg[j] + alpha * ws.dlamg[j]);
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        const OcpRowState& st = ws.rows[row_index(k, i)];
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          sum += (st.t[s] + alpha * st.dt[s]) * (st.lam[s] + alpha * st.dlam[s]);
          if (rw.kind == Kind::kSoft) sum += (st.v[s] + alpha * st.dv[s]) * (st.lamv[s] + alpha * st.dlamv[s]);
        }
      }
    }
    return sum / Scalar(ws.pairs);
  }

  static void take_step(const Problem& qp, Workspace& ws, Scalar alpha) {
    ws.alpha = alpha;
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < NX; ++i) {
        ws.x[k][i] += alpha * ws.dx[k][i];
        ws.y[k][i] += alpha * ws.dy[k][i];
      }
      if (k < N)
        for (int a = 0; a < NU; ++a) ws.u[k][a] += alpha * ws.du[k][a];
    }
    for (int j = 0; j < NG; ++j) {
      ws.g[j] += alpha * ws.dg[j];
      ws.lamg[j] += alpha * ws.dlamg[j];
    }
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          st.t[s] += alpha * st.dt[s];
          st.lam[s] += alpha * st.dlam[s];
          if (rw.kind == Kind::kSoft) {
            st.v[s] += alpha * st.dv[s];
            st.lamv[s] += alpha * st.dlamv[s];
          }
        }
      }
    }
  }

  // --- start ----------------------------------------------------------------------------------

  // Applies f(value&, is_multiplier) to every pair's slack and multiplier.
  template <typename F>
  static void for_each_pair(const Problem& qp, Workspace& ws, F f) {
    for (int j = 0; j < NG; ++j) {
      f(ws.g[j], false);
      f(ws.lamg[j], true);
    }
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          f(st.t[s], false);
          f(st.lam[s], true);
          if (rw.kind == Kind::kSoft) {
            f(st.v[s], false);
            f(st.lamv[s], true);
          }
        }
      }
    }
  }

  static void zero_iterate(const Problem& qp, Workspace& ws) {
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < NX; ++i) ws.x[k][i] = k == 0 && finite(qp.x0[i]) ? qp.x0[i] : Scalar(0);
      if (k < N)
        for (int a = 0; a < NU; ++a) ws.u[k][a] = Scalar(0);
    }
    for (int j = 0; j < Workspace::kNg; ++j) ws.g[j] = Scalar(0);
  }

  // x = (x₀, 0, …), u = y = g = 0, every slack and multiplier 1, the steps zero; counts the pairs.
  static void reset_iterate(const Problem& qp, Workspace& ws) {
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < NX; ++i) {
        ws.x[k][i] = k == 0 ? qp.x0[i] : Scalar(0);
        ws.y[k][i] = ws.dx[k][i] = ws.dy[k][i] = Scalar(0);
      }
      if (k < N)
        for (int a = 0; a < NU; ++a) ws.u[k][a] = ws.du[k][a] = Scalar(0);
    }
    for (int j = 0; j < Workspace::kNg; ++j) ws.g[j] = ws.lamg[j] = ws.dg[j] = ws.dlamg[j] = ws.rcg[j] = Scalar(0);
    for (int r = 0; r < Workspace::kRows; ++r) ws.rows[r] = OcpRowState{};
    ws.pairs = 0;
    for_each_pair(qp, ws, [&ws](Scalar& value, bool multiplier) {
      value = Scalar(1);
      if (multiplier) ++ws.pairs;
    });
  }

  static bool initial_point(const Problem& qp, Workspace& ws) {
    reset_iterate(qp, ws);
    // One affine full step from there.
    (void)residuals<true>(qp, ws);
    weights(qp, ws);
    if (!factorize(qp, ws)) return false;
    Scalar alpha_max = Scalar(1);
    if (!newton_step(qp, ws, false, Scalar(0), alpha_max)) return false;
    take_step(qp, ws, Scalar(1));
    if (ws.pairs == 0) return true;
    // Mehrotra's shift.
    Scalar min_t = Scalar(0), min_l = Scalar(0);
    for_each_pair(qp, ws, [&](Scalar& value, bool multiplier) {
      if (multiplier) min_l = min(min_l, value);
      else min_t = min(min_t, value);
    });
    const Scalar shift_t = Scalar(-1.5) * min_t, shift_l = Scalar(-1.5) * min_l;
    Scalar sum_t = Scalar(0), sum_l = Scalar(0), product = Scalar(0);
    Scalar last_t = Scalar(0);
    for_each_pair(qp, ws, [&](Scalar& value, bool multiplier) {  // pairs come as (t, λ)
      if (!multiplier) {
        last_t = value + shift_t;
        sum_t += last_t;
      } else {
        sum_l += value + shift_l;
        product += last_t * (value + shift_l);
      }
    });
    const Scalar floor = Scalar(1e-2);
    const Scalar add_t = sum_l > Scalar(0) ? Scalar(0.5) * product / sum_l : Scalar(0);
    const Scalar add_l = sum_t > Scalar(0) ? Scalar(0.5) * product / sum_t : Scalar(0);
    bool ok = true;
    for_each_pair(qp, ws, [&](Scalar& value, bool multiplier) {
      value = max(value + (multiplier ? shift_l + add_l : shift_t + add_t), floor);
      ok = ok && finite(value);
    });
    return ok;
  }

  // --- polish ---------------------------------------------------------------------------------
  //
  // After the interior point: the active set read off the iterate (a side is active when λ > t,
  // g_j = 0 when λ_g > g_j; a soft side with λ_v < v is violated and contributes its penalty ρ·v
  // as the linear term ρ·(−σ value) with λ = ρ fixed), then the equality-constrained problem on
  // the active sides by the method of multipliers with a fixed penalty ϱ per side:
  //     z⁺ = argmin J(z) − λᵀc_A(z) + ½ϱ‖c_A(z)‖²  s.t. the dynamics,   λ⁺ = λ − ϱ c_A(z⁺),
  // the minimisation one Newton step (the problem is quadratic) with the Riccati factorisation of
  // H + ϱ G_AᵀG_A, factorised once for all the iterations. Accepted only if the KKT tests hold at
  // the polished point (with t = max(c, 0), negative multipliers clipped to zero) and its KKT error
  // is below the interior point's.
  static constexpr Scalar kPolishPenalty = kFloat ? Scalar(1e2) : Scalar(1e7);
  static constexpr int kPolishIterations = 8;
  static constexpr Scalar kSeparation = Scalar(100);
  static constexpr bool kPolish = !kFloat;  // (float: the polish would not reach below the tolerance)
  static constexpr int kPolishRetries = 4;  // interior-point iterations past convergence for another polish
  static constexpr Scalar kEarlyPolish = Scalar(1e6);     // polish tried from KKT tests with kEarlyPolish·tol
  static constexpr Scalar kPolishProgress = Scalar(0.1);  // and again after each tenfold drop of the KKT error
  static constexpr int kPolishCorrections = 2;            // active-set corrections of a rejected polish
  static constexpr Scalar kPolishGiveUp = Scalar(1e-8);   // a stalled violation above this (relative) gives up
  static constexpr Scalar kPolishStall = Scalar(0.25);    // the violation must shrink by this per iteration
  static constexpr Scalar kRetryFactor = Scalar(100);     // past convergence: stop when the KKT tests fail by more
  enum : signed char { kInactive = 0, kActive = 1, kViolated = 2 };

  static Scalar kkt_error(const Measures& ms) {
    return max(max(ms.primal / (Scalar(1) + ms.primal_scale), ms.dual / (Scalar(1) + ms.dual_scale)),
               ms.gap_sum / (Scalar(1) + abs(ms.objective)));
  }
  static Scalar hessian_scale(const Problem& qp) {
    Scalar h = Scalar(0);
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < NX; ++i) h = max(h, abs(qp.Q[k][i][i]));
      if (k < N)
        for (int a = 0; a < NU; ++a) h = max(h, abs(qp.R[k][a][a]));
    }
    for (int j = 0; j < NG; ++j) h = max(h, qp.Hg[j]);
    return h > Scalar(0) ? h : Scalar(1);
  }
  static Scalar row_norm2(const Row& rw) {
    Scalar s = rw.kind == Kind::kSlack ? Scalar(1) : Scalar(0);
    for (int m = 0; m < rw.nx; ++m) s += rw.c[rw.cols[m]] * rw.c[rw.cols[m]];
    for (int m = rw.nx; m < rw.nz; ++m) s += rw.d[rw.cols[m]] * rw.d[rw.cols[m]];
    return s;
  }

  // Whether the pair (t, λ) is active: λ > t where they are far apart, else by the rates of the
  // last step (Tapia's indicators: t shrinks faster than λ where the side is active).
  static bool active_pair(Scalar t, Scalar lam, Scalar dt, Scalar dlam, Scalar alpha) {
    if (lam > kSeparation * t) return true;
    if (t > kSeparation * lam) return false;
    const Scalar t0 = t - alpha * dt, lam0 = lam - alpha * dlam;
    if (!(t0 > Scalar(0) && lam0 > Scalar(0))) return lam > t;
    return lam * t0 > t * lam0;
  }

  // The active set read off the interior point's iterate, with its multipliers.
  static void polish_classify(const Problem& qp, Workspace& ws) {
    for (int j = 0; j < NG; ++j) {
      ws.g_active[j] = active_pair(ws.g[j], ws.lamg[j], ws.dg[j], ws.dlamg[j], ws.alpha);
      ws.lamg_base[j] = ws.g_active[j] ? ws.lamg[j] : Scalar(0);
    }
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        for (int s = 0; s < 2; ++s) {
          st.mode[s] = kInactive;
          st.base[s] = Scalar(0);
          if (!finite_bound(rw.bound[s])) continue;
          if (rw.kind == Kind::kSoft && !active_pair(st.v[s], st.lamv[s], st.dv[s], st.dlamv[s], ws.alpha)) {
            st.mode[s] = kViolated;
            st.base[s] = rw.penalty;
          } else if (active_pair(st.t[s], st.lam[s], st.dt[s], st.dlam[s], ws.alpha)) {
            st.mode[s] = kActive;
            st.base[s] = st.lam[s];
          }
        }
      }
    }
  }

  // Penalties of the active sides and the factorisation of H + ϱ G_AᵀG_A; the slacks t = 0 (and
  // v = 0 off the violated soft sides) so that residuals() leaves c(z) in rp.
  static bool polish_factorize(const Problem& qp, Workspace& ws, Scalar penalty = kPolishPenalty) {
    const Scalar rho0 = penalty * hessian_scale(qp);
    for (int j = 0; j < NG; ++j) {
      ws.gdiag[j] = qp.Hg[j] + (ws.g_active[j] ? rho0 : Scalar(0));
      ws.lamg[j] = ws.lamg_base[j];
    }
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        st.weight = st.coupling = Scalar(0);
        const Scalar rho = rho0 / max(row_norm2(rw), kEpsilon);
        for (int s = 0; s < 2; ++s) {
          st.rho[s] = Scalar(0);
          if (!finite_bound(rw.bound[s])) continue;
          if (st.mode[s] == kActive) {
            st.rho[s] = rho;
            st.weight += rho;
            if (rw.kind == Kind::kSlack) {
              st.coupling += side_sign(s) * rho;
              ws.gdiag[rw.slack] += rho;
            }
          }
          st.t[s] = Scalar(0);
          if (rw.kind == Kind::kSoft && st.mode[s] != kViolated) st.v[s] = Scalar(0);
          st.lam[s] = st.base[s];
        }
      }
    }
    return factorize(qp, ws);
  }

  // One correction of the active set at a rejected polished point (a primal-dual active-set
  // step): active sides with a negative multiplier leave, violated inactive sides enter, soft
  // sides move between violated and active by their multiplier and value. Returns the number of
  // changes (0: the set stands).
  static int polish_correct(const Problem& qp, Workspace& ws, Scalar tol) {
    int changed = 0;
    for (int j = 0; j < NG; ++j) {
      if (ws.g_active[j] ? ws.lamg_base[j] < Scalar(0) : ws.g[j] < -tol) {
        ws.g_active[j] = !ws.g_active[j];
        ws.lamg_base[j] = Scalar(0);
        ++changed;
      }
    }
    for (int k = 0; k <= N; ++k) {
      const Scalar* uk = k < N ? ws.u[k] : ws.x[k];
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        const Scalar value = row_value(rw, ws.x[k], uk);
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          Scalar c = side_sign(s) * (value - rw.bound[s]);
          if (rw.kind == Kind::kSlack) c += ws.g[rw.slack];
          const Scalar slackness = tol * (Scalar(1) + abs(rw.bound[s]) + abs(value));
          const signed char before = st.mode[s];
          if (st.mode[s] == kActive && st.base[s] < Scalar(0)) {
            st.mode[s] = kInactive;
            st.base[s] = Scalar(0);
          } else if (st.mode[s] == kInactive && c < -slackness) {
            st.mode[s] = kActive;
          } else if (rw.kind == Kind::kSoft && st.mode[s] == kActive && st.base[s] > rw.penalty) {
            st.mode[s] = kViolated;
            st.base[s] = rw.penalty;
          } else if (rw.kind == Kind::kSoft && st.mode[s] == kViolated && c > slackness) {
            st.mode[s] = kActive;
          }
          changed += st.mode[s] != before;
        }
      }
    }
    return changed;
  }

  // The method of multipliers' multipliers carry about ϱ·(the rounding of c_A): with ϱ = 1e7·scale
  // and curvature far below the scale (axis_jerk_hp40: R = 0 and a snap-change weight of 1e-4,
  // against a terminal weight of 1000) that alone fails the dual test while c_A is at rounding
  // level. Such a point is solved again on the same set with ϱ·kPenaltyDrop, one more
  // factorisation; returns its measures (not finite if that solve failed), else pm.
  static constexpr Scalar kPenaltyDrop = Scalar(1e-2);
  static Measures retry_dual_limited(const Problem& qp, Workspace& ws, const Measures& pm, Scalar tol) {
    const bool dual_test_alone_fails = primal_holds(pm, tol) && gap_holds(pm, tol) && !dual_holds(pm, tol);
    if (!pm.finite || !dual_test_alone_fails) return pm;
    const Scalar penalty = kPolishPenalty * kPenaltyDrop;
    if (polish_factorize(qp, ws, penalty) && polish_iterate(qp, ws, false, kPolishIterations, nullptr, penalty)) return polish_point(qp, ws);
    Measures failed;
    failed.finite = false;
    return failed;
  }
  // The method of multipliers' iterations (see above). With t = 0 (and v = 0 off the violated
  // soft sides), residuals() leaves c(z) of every side in rp and r_d for the multipliers in lam.
  // With limit < kPolishIterations it stops after that many solves, *pending set unless it had
  // already converged, stalled or given up (the caller may go on with another call).
  static bool polish_iterate(const Problem& qp, Workspace& ws, bool early, int limit = kPolishIterations,
                             bool* pending = nullptr, Scalar penalty = kPolishPenalty) {
    if (pending) *pending = false;
    const Scalar rhog = penalty * hessian_scale(qp);  // (the penalty of g_j = 0; polish_factorize's)
    Scalar last_violation = kOcpInfinity;
    for (int iteration = 0;; ++iteration) {
      const Measures ms = residuals<true>(qp, ws);
      if (!ms.finite) return false;
      // λ ← λ − ϱc (not at the start: the interior point's λ), then the gradient of the augmented
      // Lagrangian at λ − ϱc: r_d + factor·ϱ G_Aᵀc (r_d was evaluated with the old λ).
      const Scalar factor = iteration > 0 ? Scalar(2) : Scalar(1);
      Scalar violation = Scalar(0);
      for (int j = 0; j < NG; ++j) {
        ws.lin_g[j] = ws.rd_g[j];
        if (!ws.g_active[j]) continue;
        track(violation, ws.g[j]);
        if (iteration > 0) ws.lamg_base[j] -= rhog * ws.g[j];
        ws.lin_g[j] += factor * rhog * ws.g[j];
        ws.lamg[j] = ws.lamg_base[j];
      }
      for (int k = 0; k <= N; ++k) {
        Scalar* lx = ws.lin_x[k];
        Scalar* lu = k < N ? ws.lin_u[k] : nullptr;
        for (int i = 0; i < NX; ++i) lx[i] = k >= 1 ? ws.rd_x[k][i] : Scalar(0);
        if (k < N)
          for (int a = 0; a < NU; ++a) lu[a] = ws.rd_u[k][a];
        for (int i = 0; i < rows_at(k); ++i) {
          OcpRowState& st = ws.rows[row_index(k, i)];
          if (st.mode[0] != kActive && st.mode[1] != kActive) continue;
          const Row rw = row(qp, ws, k, i);
          Scalar e = Scalar(0);
          for (int s = 0; s < 2; ++s) {
            if (st.mode[s] != kActive) continue;
            const Scalar c = st.rp[s];
            track(violation, c);
            if (iteration > 0) st.base[s] -= st.rho[s] * c;
            st.lam[s] = st.base[s];
            const Scalar w = factor * st.rho[s] * c;
            if (rw.kind == Kind::kSlack) ws.lin_g[rw.slack] += w;
            e += side_sign(s) * w;
          }
          add_row(rw, e, lx, lu);
        }
      }
      if (iteration > 0 && violation <= Scalar(10) * kEpsilon * (Scalar(1) + ms.primal_scale) &&
          ms.dual <= Scalar(1000) * kEpsilon * (Scalar(1) + ms.dual_scale))
        return true;
      if (iteration >= limit) {
        if (pending) *pending = limit < kPolishIterations;
        return true;
      }
      // An active set that cannot be met (the violation stalls): given up, left to the correction.
      // At convergence only if it stalls far from rounding level: one that stalls near it goes
      // on, the multipliers still improving (stopping there left plans 2e-8 off on the
      // ill-conditioned tube rows of dyn_coupled_hp25). An early attempt gives up at any stall
      // (cheap; the interior point goes on).
      if (iteration >= 2 && violation > kPolishStall * last_violation &&
          (early || violation > kPolishGiveUp * (Scalar(1) + ms.primal_scale)))
        return true;
      last_violation = violation;
      reduced_solve(qp, ws);
      for (int k = 0; k <= N; ++k) {
        for (int i = 0; i < NX; ++i) {
          if (k > 0) ws.x[k][i] += ws.dx[k][i];
          ws.y[k][i] += ws.dy[k][i];
        }
        if (k < N)
          for (int a = 0; a < NU; ++a) ws.u[k][a] += ws.du[k][a];
      }
      for (int j = 0; j < NG; ++j) ws.g[j] += ws.dg[j];
    }
  }

  // The polished point in the interior point's form (slacks t = max(c, 0), multipliers clipped to
  // their sign, soft sides' v and λ_v), and its KKT measures.
  static Measures polish_point(const Problem& qp, Workspace& ws) {
    Scalar side_sum[Workspace::kNg] = {};  // Σλ of the sides each g_j relaxes
    for (int j = 0; j < NG; ++j) ws.g[j] = ws.g_active[j] ? Scalar(0) : max(ws.g[j], Scalar(0));
    for (int k = 0; k <= N; ++k) {
      const Scalar* uk = k < N ? ws.u[k] : ws.x[k];
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        const Scalar value = row_value(rw, ws.x[k], uk);
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          Scalar c = side_sign(s) * (value - rw.bound[s]);
          if (rw.kind == Kind::kSlack) c += ws.g[rw.slack];
          if (rw.kind == Kind::kSoft) {
            if (st.mode[s] == kViolated) {
              st.v[s] = max(-c, Scalar(0));
              st.lam[s] = rw.penalty;
            } else {
              st.v[s] = Scalar(0);
              st.lam[s] = st.mode[s] == kActive ? min(max(st.base[s], Scalar(0)), rw.penalty) : Scalar(0);
            }
            st.lamv[s] = rw.penalty - st.lam[s];
            c += st.v[s];
          } else {
            st.lam[s] = st.mode[s] == kActive ? max(st.base[s], Scalar(0)) : Scalar(0);
          }
          if (rw.kind == Kind::kSlack) side_sum[rw.slack] += st.lam[s];
          st.t[s] = max(c, Scalar(0));
        }
      }
    }
    // An active g_j = 0 takes its multiplier from its own stationarity row, Hg·0 + fg − Σλ − λ_g = 0,
    // exactly: the method of multipliers' estimate carries ϱ·(rounding of g), which with ϱ = 1e7·Hg
    // is above the dual tolerance. (A negative one makes the correction free g_j.)
    for (int j = 0; j < NG; ++j) {
      if (ws.g_active[j]) ws.lamg_base[j] = qp.fg[j] - side_sum[j];
      ws.lamg[j] = ws.g_active[j] ? max(ws.lamg_base[j], Scalar(0)) : Scalar(0);
    }
    return residuals(qp, ws);
  }

  // --- result ---------------------------------------------------------------------------------

  static bool iterate_finite(const Workspace& ws) {
    Scalar s = Scalar(0);
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < NX; ++i) s += abs(ws.x[k][i]);
    for (int k = 0; k < N; ++k)
      for (int a = 0; a < NU; ++a) s += abs(ws.u[k][a]);
    for (int j = 0; j < NG; ++j) s += abs(ws.g[j]);
    return finite(s);
  }

  // Copies the iterate (zero if not finite) and evaluates objective and primal residual.
  static void finish(const Problem& qp, const Workspace& ws, Result& res, int iterations, Scalar dual) {
    const bool ok = iterate_finite(ws);
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < NX; ++i) res.x[k][i] = ok ? ws.x[k][i] : (finite(qp.x0[i]) && k == 0 ? qp.x0[i] : Scalar(0));
      if (k < N)
        for (int a = 0; a < NU; ++a) res.u[k][a] = ok ? ws.u[k][a] : Scalar(0);
    }
    for (int j = 0; j < (NG > 0 ? NG : 1); ++j) res.g[j] = ok && NG > 0 ? ws.g[j] : Scalar(0);
    res.iterations = iterations;
    res.polished = false;
    res.dual_residual = ok ? dual : kOcpInfinity;
    Scalar obj = Scalar(0), viol = Scalar(0);
    for (int k = 0; k <= N; ++k) {
      const Scalar* xk = res.x[k];
      const Scalar* uk = k < N ? res.u[k] : res.x[k];
      for (int i = 0; i < NX; ++i) {
        Scalar qx = Scalar(0);
        for (int j = 0; j < NX; ++j) qx += qp.Q[k][i][j] * xk[j];
        obj += xk[i] * (Scalar(0.5) * qx + qp.q[k][i]);
      }
      if (k < N) {
        for (int a = 0; a < NU; ++a) {
          Scalar v = Scalar(0);
          for (int j = 0; j < NU; ++j) v += Scalar(0.5) * qp.R[k][a][j] * uk[j];
          for (int j = 0; j < NX; ++j) v += qp.S[k][a][j] * xk[j];
          obj += uk[a] * (v + qp.r[k][a]);
        }
        for (int i = 0; i < NX; ++i) {
          Scalar v = qp.b[k][i] - res.x[k + 1][i];
          for (int j = 0; j < NX; ++j) v += qp.A[k][i][j] * xk[j];
          for (int a = 0; a < NU; ++a) v += qp.B[k][i][a] * uk[a];
          track(viol, v);
        }
      }
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        const Scalar value = row_value(rw, xk, uk);
        const Scalar relax = rw.kind == Kind::kSlack ? res.g[rw.slack] : Scalar(0);
        for (int s = 0; s < 2; ++s) {
          if (!finite_bound(rw.bound[s])) continue;
          const Scalar shortfall = -(side_sign(s) * (value - rw.bound[s]) + relax);
          if (!(shortfall > Scalar(0))) continue;
          if (rw.kind == Kind::kSoft) obj += rw.penalty * shortfall;
          else viol = max(viol, shortfall);
        }
      }
    }
    for (int j = 0; j < NG; ++j) {
      obj += res.g[j] * (Scalar(0.5) * qp.Hg[j] * res.g[j] + qp.fg[j]);
      viol = max(viol, -res.g[j]);
    }
    res.objective = obj;
    res.primal_residual = viol;
  }

  static OcpStatus solve(const Problem& qp, const OcpSettings& settings, Workspace& ws, Result& res) {
    res.warm = false;
    res.warm_rounds = 0;
    const OcpStatus status = solve_checked(qp, settings, ws, res);
    remember_active_set(qp, settings, ws, res, status);
    return status;
  }

  // --- warm start (see WARM START) --------------------------------------------------------------
  static constexpr int kWarmCorrections = 7;  // active-set corrections before the interior point takes over
  static constexpr int kWarmSignIterations = 2;  // method-of-multipliers solves before a set is corrected

  // The kept active set as the polish's modes and multipliers (moved one stage on with `shift`).
  static void load_warm_set(const Problem& qp, Workspace& ws, bool shift) {
    for (int j = 0; j < NG; ++j) {
      ws.g_active[j] = ws.warm_g_active[j];
      ws.lamg_base[j] = ws.g_active[j] ? ws.warm_lamg[j] : Scalar(0);
    }
    for (int k = 0; k <= N; ++k) {
      const int from = shift && k + 1 < N ? k + 1 : k;
      for (int i = 0; i < rows_at(k); ++i) {
        const Row rw = row(qp, ws, k, i);
        OcpRowState& st = ws.rows[row_index(k, i)];
        for (int s = 0; s < 2; ++s) {
          signed char mode = finite_bound(rw.bound[s]) ? ws.warm_mode[row_index(from, i)][s] : static_cast<signed char>(kInactive);
          if (mode == kViolated && rw.kind != Kind::kSoft) mode = kActive;  // (a row made hard since)
          st.mode[s] = mode;
          st.base[s] = mode == kActive ? ws.warm_base[row_index(from, i)][s] : mode == kViolated ? rw.penalty : Scalar(0);
          if (rw.kind == Kind::kSoft) {
            st.v[s] = Scalar(0);
            st.lamv[s] = rw.penalty - st.base[s];
          }
        }
      }
    }
  }

  // The equality-constrained solve on the kept active set, corrected at most kWarmCorrections
  // times; true (with the point in res) when a point passes the KKT tests.
  static bool warm_solve(const Problem& qp, const OcpSettings& settings, Workspace& ws, Result& res, Scalar tol) {
    reset_iterate(qp, ws);
    load_warm_set(qp, ws, settings.shift_warm_start);
    int last_changes = 0;
    // Each tried set costs about what an interior-point iteration does (one factorisation and a
    // few solves), so max_iterations (the deadline) bounds their number too.
    const int sets = settings.max_iterations < kWarmCorrections + 1 ? settings.max_iterations : kWarmCorrections + 1;
    for (int round = 0; round < sets; ++round) {
      res.warm_rounds = round + 1;
      if (!polish_factorize(qp, ws)) return false;
      // Two solves give the set's solution and multipliers well enough for their signs (the
      // method of multipliers with ϱ = 1e7·scale); a set that changes goes on from there, cheaply.
      bool pending = false;
      if (!polish_iterate(qp, ws, false, kWarmSignIterations, &pending)) return false;
      const int changes = polish_correct(qp, ws, tol);
      if (changes > 0) {
        if (round > 0 && changes > 2 * last_changes + 2) return false;  // oscillating (see WARM START)
        last_changes = changes;
        continue;
      }
      if (pending && !polish_iterate(qp, ws, false)) return false;
      const Measures pm = polish_point(qp, ws);
      if (!pm.finite || !iterate_finite(ws)) return false;
      // Accepted only as the solution of its active set: still no side would change at the
      // converged point (a guard: the check after two solves caught every wrong set of the
      // horizon sweep; the KKT tests alone, before that check existed, passed plans 6.4e-7 off
      // the condensed method's on dyn_coupled_hp100).
      if (polish_correct(qp, ws, tol)) continue;
      const Measures retried = retry_dual_limited(qp, ws, pm, tol);
      if (!retried.finite || !converged(retried, tol)) return false;
      finish(qp, ws, res, 0, retried.dual);
      res.warm = true;
      return true;
    }
    return false;
  }

  // After a solve with warm_start: an optimal one keeps its active set for the next warm start
  // (the accepted polish's or warm solve's, else the interior point's classified); any other
  // solve forgets it (without warm_start nothing is kept: the copy would be work for nothing).
  static void remember_active_set(const Problem& qp, const OcpSettings& settings, Workspace& ws, const Result& res,
                                  OcpStatus status) {
    ws.has_warm = kPolish && settings.warm_start && status == OcpStatus::kOptimal;
    if (!ws.has_warm) return;
    if (!res.polished && !res.warm) polish_classify(qp, ws);
    for (int j = 0; j < NG; ++j) {
      ws.warm_g_active[j] = ws.g_active[j];
      ws.warm_lamg[j] = ws.lamg_base[j];
    }
    for (int r = 0; r < N * NC + NCN; ++r) {
      for (int s = 0; s < 2; ++s) {
        ws.warm_mode[r][s] = ws.rows[r].mode[s];
        ws.warm_base[r][s] = ws.rows[r].base[s];
      }
    }
  }

  static OcpStatus solve_checked(const Problem& qp, const OcpSettings& settings, Workspace& ws, Result& res) {
    structure(qp, ws);  // (first: every row product, even finish()'s, reads the rows' nonzeros)
    if (!data_valid(qp, ws)) {
      zero_iterate(qp, ws);
      finish(qp, ws, res, 0, kOcpInfinity);
      res.objective = res.primal_residual = res.dual_residual = kOcpInfinity;
      return OcpStatus::kNumericalFailure;
    }
    const Scalar tol = settings.tolerance > Scalar(0) ? settings.tolerance : kDefaultTolerance;
    if (trivially_infeasible(qp, ws, tol)) {
      zero_iterate(qp, ws);
      finish(qp, ws, res, 0, kOcpInfinity);
      return OcpStatus::kInfeasible;
    }
    if (kPolish && settings.warm_start && ws.has_warm && warm_solve(qp, settings, ws, res, tol)) return OcpStatus::kOptimal;
    if (!initial_point(qp, ws)) {
      finish(qp, ws, res, 0, kOcpInfinity);
      return OcpStatus::kNumericalFailure;
    }
    // `converged_at` >= 0: res holds the interior point's converged iterate of that iteration (the
    // result unless a polish is accepted); the iterations go on for at most kPolishRetries more,
    // each followed by a polish attempt.
    int converged_at = -1;
    Scalar last_attempt = kOcpInfinity;  // the KKT error at the last early polish attempt
    for (int iteration = 0;; ++iteration) {
      const Measures ms = residuals(qp, ws);
      if (converged_at >= 0) {  // past convergence: polish attempts only
        if (!ms.finite || !converged(ms, kRetryFactor * tol)) return OcpStatus::kOptimal;
        if (converged(ms, tol)) finish(qp, ws, res, iteration, ms.dual);
        if (try_polish(qp, ws, res, tol, ms, iteration)) return OcpStatus::kOptimal;
        if (iteration - converged_at >= kPolishRetries || iteration >= settings.max_iterations) return OcpStatus::kOptimal;
      } else if (!ms.finite) {
        finish(qp, ws, res, iteration, ms.dual);
        return OcpStatus::kNumericalFailure;
      } else if (converged(ms, tol)) {
        finish(qp, ws, res, iteration, ms.dual);
        converged_at = iteration;
        if (try_polish(qp, ws, res, tol, ms, iteration)) return OcpStatus::kOptimal;
        if (!kPolish || iteration - converged_at >= kPolishRetries || iteration >= settings.max_iterations) return OcpStatus::kOptimal;
      } else if (kPolish && converged(ms, kEarlyPolish * tol) && !(kkt_error(ms) > kPolishProgress * last_attempt)) {
        // Close to convergence: a polish may already certify the solution (tried again once the
        // KKT error has dropped by kPolishProgress).
        last_attempt = kkt_error(ms);
        finish(qp, ws, res, iteration, ms.dual);
        if (try_polish(qp, ws, res, tol, ms, iteration, true)) return OcpStatus::kOptimal;
      } else if (infeasible(ms, tol)) {
        finish(qp, ws, res, iteration, ms.dual);
        return OcpStatus::kInfeasible;
      } else if (iteration >= settings.max_iterations) {
        finish(qp, ws, res, iteration, ms.dual);
        return try_polish(qp, ws, res, tol, ms, iteration) ? OcpStatus::kOptimal : OcpStatus::kMaxIterations;
      }
      weights(qp, ws);
      bool ok = factorize(qp, ws);
      Scalar alpha = Scalar(1), alpha_max = Scalar(1);
      if (ok) ok = newton_step(qp, ws, false, Scalar(0), alpha_max, ws.pairs == 0);  // predictor (Δy only if final)
      if (ok && ws.pairs > 0) {
        const Scalar ratio = ms.mu > Scalar(0) ? min(trial_mu(qp, ws, alpha_max) / ms.mu, Scalar(1)) : Scalar(0);
        const Scalar sigma_mu = ratio * ratio * ratio * ms.mu;
        ok = newton_step(qp, ws, true, sigma_mu, alpha_max);  // corrector
        // Fraction to the boundary 0.998, closer (1 − μ) once μ is small, except with equality
        // rows (see kEqualityRelaxation): both sides of one have slacks within 2ε_eq of zero, so
        // their Σ = λ/t is large from the start, and 1 − μ lets it reach 1e20 and more in one step;
        // rows that pin a stage's state in more directions than it has inputs (terminal
        // equalities and bounds) then leave P indefinite in Qe − SeᵀRe⁻¹Se.
        const Scalar tau = ws.has_equality ? kFractionToBoundary : max(kFractionToBoundary, Scalar(1) - ms.mu);
        alpha = min(Scalar(1), tau * alpha_max);
        // A corrector that would raise μ once the primal and dual tests hold: the predictor was
        // blocked early and its second-order term ΔtΔλ, that of a full step, is far off;
        // Mehrotra's method can cycle on it (seen on axis_jerk_hp40's moves: μ up tenfold every
        // fourth iteration, for 2000 iterations). The step is then the centring step alone,
        // r_c = tλ − σμ (see Iteration, 4a). (Not before: there μ may rise as the residuals
        // fall, and on an infeasible problem the multipliers must grow for the certificate.)
        if (ok && feasible(ms, tol) && trial_mu(qp, ws, alpha) > ms.mu) {
          ok = newton_step(qp, ws, false, sigma_mu, alpha_max);
          alpha = min(Scalar(1), tau * alpha_max);
        }
      }
      if (!ok) {
        if (converged_at >= 0) return OcpStatus::kOptimal;
        // (the step is lost, the iterate is not: a polish may still certify it)
        finish(qp, ws, res, iteration, ms.dual);
        return try_polish(qp, ws, res, tol, ms, iteration) ? OcpStatus::kOptimal : OcpStatus::kNumericalFailure;
      }
      take_step(qp, ws, alpha);
    }
  }

  // Polishes the iterate (saved first, restored if the polish is not accepted); true if accepted,
  // with the polished point in res.
  static bool try_polish(const Problem& qp, Workspace& ws, Result& res, Scalar tol, const Measures& ms, int iteration,
                         bool early = false) {
    if (!kPolish) return false;
    save(qp, ws, true);
    polish_classify(qp, ws);
    for (int round = 0; polish_factorize(qp, ws) && polish_iterate(qp, ws, early); ++round) {
      Measures pm = polish_point(qp, ws);
      if (!early) pm = retry_dual_limited(qp, ws, pm, tol);
      if (pm.finite && iterate_finite(ws) && converged(pm, tol) && kkt_error(pm) < kkt_error(ms)) {
        finish(qp, ws, res, iteration, pm.dual);
        res.polished = true;
        return true;
      }
      if (early || round >= kPolishCorrections || !polish_correct(qp, ws, tol)) break;
    }
    save(qp, ws, false);
    (void)residuals<true>(qp, ws);  // (the polish overwrote r_d, r_e, r_p: the interior point's step needs them)
    return false;
  }
  // Saves (or restores) the iterate: x, u, y, g, λ_g, every row's t, λ, v, λ_v.
  static void save(const Problem& qp, Workspace& ws, bool store) {
    (void)qp;
    auto move = [store](Scalar& live, Scalar& kept) {
      if (store) kept = live;
      else live = kept;
    };
    for (int k = 0; k <= N; ++k) {
      for (int i = 0; i < NX; ++i) {
        move(ws.x[k][i], ws.saved_x[k][i]);
        move(ws.y[k][i], ws.saved_y[k][i]);
      }
      if (k < N)
        for (int a = 0; a < NU; ++a) move(ws.u[k][a], ws.saved_u[k][a]);
    }
    for (int j = 0; j < NG; ++j) {
      move(ws.g[j], ws.saved_g[j][0]);
      move(ws.lamg[j], ws.saved_g[j][1]);
    }
    for (int r = 0; r < N * NC + NCN; ++r) {
      OcpRowState& st = ws.rows[r];
      for (int s = 0; s < 2; ++s) {
        move(st.t[s], ws.saved_rows[r][s][0]);
        move(st.lam[s], ws.saved_rows[r][s][1]);
        move(st.v[s], ws.saved_rows[r][s][2]);
        move(st.lamv[s], ws.saved_rows[r][s][3]);
      }
    }
  }
};

template <int N, int NX, int NU, int NC, int NCN, int NG>
OcpStatus ocp_solve(const Ocp<N, NX, NU, NC, NCN, NG>& p, const OcpSettings& s, OcpWorkspace<N, NX, NU, NC, NCN, NG>& ws,
                    OcpResult<N, NX, NU, NC, NCN, NG>& res) {
  return OcpInteriorPoint<N, NX, NU, NC, NCN, NG>::solve(p, s, ws, res);
}

}  // namespace ocp
