// ============================================================================================
// Dense strictly convex QP: Goldfarb–Idnani dual active-set method (fixed sizes, no heap)
// ============================================================================================
//
// This file is pasted verbatim into every emitted solver, inside the solver's namespace, after
// `#include <cmath>` and `using Scalar = double;` (or float). It uses only <cmath>.
//
// PROBLEM
//
//     min  ½ xᵀH x + fᵀx     s.t.   lbA ≤ A x ≤ ubA,   lb ≤ x ≤ ub,      H = Hᵀ ≻ 0,
//
// (optionally with some rows soft: an exact penalty on their violation instead, see SOFT ROWS)
// with |bound| ≥ kQpInfinity meaning "no bound". Every finite side is one inequality in the
// "≥" form  nₖᵀx ≥ bₖ  used below:
//
//     lower side of row r:    aᵣᵀx ≥ lbAᵣ        (nₖ = +aᵣ,  bₖ = +lbAᵣ)
//     upper side of row r:   −aᵣᵀx ≥ −ubAᵣ       (nₖ = −aᵣ,  bₖ = −ubAᵣ)
//     bounds: the same with aᵣ replaced by the unit vector eᵢ (so nₖᵀv = ±vᵢ costs nothing).
//
// Constraint ids: k = 2·j + side, j < M a general row, j ≥ M the bound on x[j − M],
// side 0 = lower, 1 = upper. sₖ(x) = nₖᵀx − bₖ is the slack; sₖ < 0 means violated.
//
// OPTIMALITY (KKT) for an active set 𝒜 with normals N = [nₖ]ₖ∈𝒜:
//
//     H x + f = N u,   u ≥ 0,   Nᵀx = b_𝒜,   sₖ(x) ≥ 0 for all k.
//
// Reported multipliers follow the OSQP convention  H x + f + Aᵀy_rows + y_bounds = 0  with
// y > 0 where the upper side is active and y < 0 where the lower side is active:
// y_j = u(upper side of j) − u(lower side of j).
//
// THE METHOD (Goldfarb & Idnani 1983, "A numerically stable dual method for solving strictly
// convex quadratic programs"; the QuadProg/QuadProg++ family).
//
//   Factorisation. Cholesky H = L Lᵀ once, J = L⁻ᵀ, so that Jᵀ H J = I. Throughout, J is kept
//   as J = L⁻ᵀ Q with Q orthogonal, and
//                 Jᵀ N = [ R ]      R (q×q) upper triangular, q = |𝒜|.
//                        [ 0 ]
//   Write J = [J₁ J₂] (q and n − q columns). Then J₂ spans the H-orthogonal complement of the
//   active normals: J₂J₂ᵀ is the reduced inverse Hessian, and N⁺ = R⁻¹J₁ᵀ a generalised inverse.
//   The code stores Jt = Jᵀ (row i of Jt is column i of J) so every operation is a contiguous
//   dot product or axpy over rows.
//
//   Start. x = −H⁻¹ f (the unconstrained minimiser), 𝒜 = ∅. This is dual feasible (u = ∅ ≥ 0).
//
//   Step 1 (choose). If no constraint has sₖ(x)/‖nₖ‖ < −tol·(1 + |bₖ|/‖nₖ‖), x is optimal: stop. Otherwise pick a
//   violated p (any violated one keeps the method correct). Warm start: first the constraints of
//   the previous solve's final active set, in their previous order; otherwise the most violated
//   one, measured as sₖ / ‖nₖ‖, and after kSteepestEdgeAfter changes as sₖ / ‖J₂ᵀnₖ‖ (STEEPEST
//   EDGE). u⁺ = 0 is the multiplier of p.
//
//   Step 2 (directions).  d = Jᵀ n_p,  d = [d₁; d₂],
//        primal direction   z = J₂ d₂            (moves x in the null space of the active normals)
//        dual direction     r = R⁻¹ d₁           (how active multipliers change per unit of u⁺)
//   Along x + t z, u − t r, u⁺ + t the equation H x + f = N u + u⁺ n_p stays exact, because
//   H z = n_p − N r.  The slack of p grows at the rate zᵀn_p = ‖d₂‖² ≥ 0.
//
//   Step 3 (step length).
//        t₁ = min { uⱼ / rⱼ : rⱼ > 0 }  (dual step: first active multiplier that reaches zero)
//        t₂ = −s_p / (zᵀn_p)           (full step: p becomes satisfied with equality)
//   t₂ = ∞ when ‖d₂‖ ≤ κ‖d‖, i.e. n_p lies (numerically) in the span of the active normals.
//   t = min(t₁, t₂).
//     • t = ∞: no primal step and no multiplier blocks ⇒ the QP is infeasible.
//     • t₂ = ∞ (dependent p): u ← u − t r, u⁺ ← u⁺ + t, drop the blocking constraint, go to 2.
//     • t = t₂: x ← x + t z, u ← u − t r, u⁺ ← u⁺ + t, add p to 𝒜, go to 1.
//     • t = t₁ < t₂ (partial step): the same update, drop the blocking constraint, go to 2
//       (p stays the constraint being added).
//   The dual objective increases strictly at every non-degenerate step and no active set repeats,
//   so the method terminates in finitely many steps (in exact arithmetic).
//
//   Adding p (q → q + 1). An orthogonal transformation of columns q … n−1 of J only (so R is
//   untouched) zeroes d below position q: one Householder reflection (see add_constraint), J ← J P,
//   d ← P d = [d₁; ‖d₂‖; 0]. Then column q of R is d[0 … q].
//
//   Dropping the constraint at position l. Remove column l of R; R becomes upper Hessenberg in
//   columns l … q−2. Givens rotations on rows (j, j+1), j = l … q−2, restore the triangle; the
//   same rotations are applied to columns (j, j+1) of J, preserving Jᵀ N = [R; 0].
//
//   Cost per step: O(n²) for d, z and the update of J, O(q²) for r. A general row costs only
//   its structural span [row_begin, row_end); a bound costs O(n) (d is a column of Jt).
//
//   LAZY J (n ≥ 24). Forming L⁻¹ costs n³/6 multiply-adds, as much as the Cholesky factor
//   itself, yet most warm-started solves add one or two constraints and stop. So J starts
//   implicit: Q = P₀D₀P₁D₁ with the Householder reflections Pₖ = I − βₖvₖvₖᵀ of the additions
//   (and Dₖ the sign flip of column qₖ), and every product goes through the factor instead:
//        d = Jᵀn = Qᵀ(L⁻¹n),   z = J₂d₂ = L⁻ᵀ(Q[0; d₂]),   x = −L⁻ᵀL⁻¹f,
//   triangular solves of n²/2 (from the normal's first nonzero for L⁻¹n) plus O(n) per
//   reflection, while R lives in R_lazy and U = Lᵀ stays in R. The third addition or the first
//   drop (whose Givens rotations act on J itself) forms Jt = D₁P₁D₀P₀L⁻¹ and goes on as above;
//   a warm start from more than two sides forms J at once.
//   Two reflections at most: each further implicit step costs about n² more than an explicit
//   one, and forming J then costs n² per reflection more than the explicit updates would have,
//   so more of them slowed the solves with many changes (docs/benchmarks.md, "J formed only when
//   needed"). Below n = 24, L⁻¹ is cheap and J is always explicit.
//
//   Final refinement. With 𝒜 fixed the KKT system is linear and (J, R) factorises it:
//        δx = −J₂J₂ᵀ ρ_d − J₁R⁻ᵀ ρ_p,   δu = R⁻¹(−R⁻ᵀ ρ_p + J₁ᵀ ρ_d),
//   for residuals ρ_d = H x + f − N u and ρ_p = Nᵀx − b_𝒜. One or two such steps remove the
//   rounding accumulated by x ← x + t z; a step is kept only if it reduces the residual and keeps
//   u ≥ 0. Refinement may push an inactive side past its tolerance, so the sides are scanned
//   again unless the step is too short for that: a side moves by at most ‖δx‖₂ in distance
//   units (|aᵀδx|/‖a‖ ≤ ‖δx‖₂), and the last scan measured how far the closest side was from its
//   tolerance (at least tol for a side not violated at all). Last, every active bound within the
//   tolerance of its value is set to it exactly (xᵢ = lbᵢ or ubᵢ): the steps leave it off by
//   their rounding.
//
// STEEPEST EDGE (long solves)
//
//   A full step on p raises the dual objective by ½ sₚ² / ‖d₂‖² with ‖d₂‖² = ‖J₂ᵀnₚ‖² = nₚᵀJ₂J₂ᵀnₚ,
//   the H-metric length of nₚ's part outside the active normals. The distance sₖ/‖nₖ‖ ignores
//   that part, and on cold starts with many active bounds it picks sides that later steps drop
//   again (the axis tracker's moves: up to 345 changes). Dividing by ‖J₂ᵀnₖ‖ instead, the rule of
//   dual steepest-edge pricing in the dual simplex method, took the same solves to 74. The weights
//   wₖ = ‖J₂ᵀnₖ‖² (one per group: both sides share nₖ up to sign) cost (n − q)·nnz(A) to form, so
//   a solve forms them only after kSteepestEdgeAfter changes (warm-started solves mostly stop
//   before), and then keeps them exact at O(nnz(A) + n) per change, because J₂ changes by one
//   direction at a time:
//        addition of p:   J₂J₂ᵀ loses z zᵀ/‖d₂‖²         ⇒  wₖ −= (zᵀnₖ)² / ‖d₂‖²,
//        drop:            column q of J joins J₂          ⇒  wₖ += (Jt[q]·nₖ)²   (q after the drop).
//   The chosen p's weight is reset to the exact ‖d₂‖² its step computes, so the updates' rounding
//   stops there. From then on the previous active set no longer comes first: a solve that got
//   this long did not find its answer in it. The rule changes only the path, not the optimum.
//   Row values: an addition's update forms aᵣᵀz for every row r, and its full step moves x by
//   t·z, so the same products move kept values aᵣᵀx by t·aᵣᵀz, and step 1 reads them instead of
//   computing every aᵣᵀx again (one pass over A less per addition). A drop's or a cap's partial
//   step forgets them (step 1 computes them once more), and so does every call of iterate(); a
//   scan that finds nothing violated on moved values is repeated on values computed from x, so
//   the stopping test is the one without them.
//   It is chosen per problem (QpWorkspace's kSteepestEdge, the description's
//   solver.steepest_edge): on the thesis's vehicle QPs, whose long solves are tube and rate rows,
//   it did not reduce the changes, and its updates cost more than the O(n²) step itself there
//   (docs/benchmarks.md, "Steepest edge for long cold starts").
//
// SOFT ROWS (DenseQp<…, kSoftRows = true>; without it none of this code is compiled)
//
//   A row with 0 < ρ = row_penalty[r] < ∞ is soft: each side k costs φ(vₖ) = ρ·vₖ + q·vₖ², vₖ =
//   max(0, −sₖ(x)) its violation, q = row_quadratic[r] ≥ 0 — an exact (L1) penalty per row, with
//   no slack variable. By duality, φ's subgradient at v = 0 is [0, ρ]: a soft side is an ordinary
//   constraint whose multiplier is capped, 0 ≤ uₖ ≤ ρ, and for u > ρ the side is violated.
//
//   Saturation. Step 3 gets a third length,
//        t₃ = min { (ρ − uⱼ)/(−rⱼ) : j soft, rⱼ < 0 }  and  ρ − u⁺ if p is soft,
//   where a soft multiplier reaches its cap. There the side saturates: it leaves 𝒜 (or p is not
//   added) and its term ρ·nₖ moves from N u into the linear term, f_eff = f − ρ nₖ. x is
//   continuous at that point, so H x + f_eff = N u + u⁺ n_p stays exact and the dual path goes
//   on (for q = 0 the same iteration continues; x and u are not touched).
//   A saturated side equals the linear term −ρ nₖᵀx plus its reversal −nₖᵀx ≥ −bₖ (the row back
//   inside its bound) with multiplier w = ρ − uₖ ∈ [0, ρ]. The reversal (id kReversed + k) is the
//   only candidate of a saturated group in step 1, enters when violated, and is capped by ρ as
//   well: when w reaches ρ, uₖ = 0 and the saturation ends (f_eff += ρ nₖ, the reversal leaves).
//   Both transitions are f_eff −= ρ·n of the capped normal.
//
//   Quadratic weight (q > 0). On a saturated side φ = ρ v + q v² with v = bₖ − nₖᵀx ≥ 0 is smooth
//   and quadratic: f_eff = f − (ρ + 2q bₖ) nₖ and H_eff = H + 2q nₖnₖᵀ. Since H changes, the
//   factorisation does not carry over: a saturation (or its end) of a side with q > 0 restarts the
//   method on the new subproblem (H_eff, f_eff) — x = −H_eff⁻¹f_eff, 𝒜 = ∅, warm started from
//   the active set reached so far — which is again strictly convex and dual feasible. The cost is
//   one factorisation per change of that saturation; the saturation of the previous solve is
//   where the next one starts (warm start), so a row that stays violated costs nothing after its
//   first solve. Each restart counts as an iteration: max_iterations bounds them.
//   (Alternatives: explicit slack variables, one per soft row, grow n by the number of soft rows,
//   O(n³) per solve; a regularised dual with a 1/(2q) diagonal needs a factorisation of
//   changing dimension. Measured in docs/benchmarks.md.)
//
//   Reporting. y of a saturated side is −sign·(ρ + 2q·v) on its row (uₖ on the row's normal), plus
//   the reversal's w with the opposite sign; the objective is ½xᵀHx + fᵀx + Σ φ(vₖ); soft rows
//   are left out of the primal residual (their violation is paid for), and the final KKT check
//   takes the stationarity of the original H, f with these multipliers, so it certifies the
//   penalised problem. Warm start keeps the saturated sides in QpWorkspace::saturated.
//
// WHY THIS METHOD FOR SMALL DENSE MPC QPs
//
//   • Cheap start: the unconstrained minimiser needs no phase 1 and is usually close to the
//     constrained one; every iterate is dual feasible and the dual objective is monotone, so
//     active sets do not repeat (exact arithmetic) and the method typically stops after a small
//     multiple of |active set| steps (max_iterations guards against rounding-induced cycling).
//   • One factorisation of H per solve (Cholesky and L⁻¹, about 2n³/3 flops); each active-set
//     change is an O(n²) update of (J, R) by orthogonal transformations — numerically stable,
//     no refactorisation.
//   • All memory has compile-time size: n×n for J, a packed triangle each for R and H, the rows
//     of A over their structural spans only, and a few vectors. No heap.
//   • Natural warm start: consecutive MPC problems have nearly the same active set; letting the
//     previous active set decide which violated constraint enters first keeps the method a
//     correct GI iteration while removing most of the partial steps and drops. With
//     qp_shift_warm_start the remembered set is moved one stage on first, for horizons where
//     bands of stages are active together (measured in docs/benchmarks.md).
//   • Bounds (the most frequent constraints in MPC: input limits) cost O(n) per evaluation, and
//     condensed rows only their nonzero span (rate rows are two-element differences).
//
// STATUS
//   kOptimal          all violations ≤ tol·(‖nₖ‖ + |bₖ|) at x, u ≥ 0, and the final KKT check
//                     (kkt_met: every side within its own tolerance after refinement, the active
//                     ones with equality, stationarity
//                     relative to ‖H‖ and ‖x‖, and per variable after a Jacobi scaling) holds.
//   kMaxIterations    add + drop steps reached max_iterations; the result is the last iterate.
//   kInfeasible       a violated constraint can be neither reached (t₂ = ∞) nor traded (t₁ = ∞)
//                     and its Farkas certificate holds (n_p − N r vanishes to rounding and the
//                     combined bounds leave a gap beyond the rounding of its sum, see
//                     infeasibility_certified), or some lower bound exceeds its upper bound.
//   kNumericalFailure H not positive definite (Cholesky pivot ≤ ε_piv·Hᵢᵢ, or ≤ pivot_floor when
//                     that is set), NaN/Inf in data,
//                     a row layout that does not fit (see qp_pack_rows), a final point whose
//                     KKT residuals miss the tolerance (it is never called optimal), or an
//                     infeasibility the certificate does not confirm (never called infeasible).
//   In every case result.x is finite (last iterate, or the origin clipped to the bounds).
// ============================================================================================

constexpr Scalar kQpInfinity = Scalar(1e20);  // |bound| >= this means "no bound"

enum class QpStatus : int { kOptimal = 0, kMaxIterations = 1, kInfeasible = 2, kNumericalFailure = 3 };

struct QpSettings {
  Scalar tolerance;     // accepted constraint violation (absolute); <= 0 selects a default
  int max_iterations;   // maximum number of add + drop steps
  bool warm_start;      // prefer the previous active set when choosing violated constraints
  Scalar pivot_floor;   // > 0: also a Cholesky pivot of H at or below this (absolute) is kNumericalFailure
};

// short where every index of an array fits in it, else int: index arrays are the part of the
// workspace that a smaller type shrinks for free (an embedded target's RAM is the limit).
template <bool kFitsShort> struct SmallIndex { using type = int; };
template <> struct SmallIndex<true> { using type = short; };
template <int kLargest> using IndexUpTo = typename SmallIndex<(kLargest <= 32767)>::type;

// min ½xᵀHx + fᵀx  s.t.  lbA ≤ A x ≤ ubA,  lb ≤ x ≤ ub.
//
// Storage is packed, because in condensed MPC most of a dense A is structural zeros and H is
// symmetric: H keeps its upper triangle row by row, and row r of A keeps only the columns
// [row_begin[r], row_end[r]) — everything outside that span is zero — as row_end − row_begin
// values from a[row_start[r]]. K is the capacity for those values (default: every row dense).
// A row may mirror the row before it (row_mirror): the two share their stored values. Set the
// spans (and the mirrors), call qp_pack_rows() to place the rows one after another (it zeroes
// them), then write coefficients through coefficient(r, c).
template <int N, int M, int K = (M > 0 ? M : 1) * N, bool kSoftRows = false>
struct DenseQp {
  static_assert(N > 0, "a QP needs at least one variable");
  static_assert(M >= 0, "negative number of rows");
  static_assert(K > 0, "the row storage needs at least one value");
  static constexpr int kRowSlots = M > 0 ? M : 1;
  static constexpr int kTriangle = N * (N + 1) / 2;
  static constexpr int kRowCapacity = K;
  static constexpr int kSoftSlots = kSoftRows && M > 0 ? M : 1;
  Scalar H[kTriangle];  // Hᵢₖ for k ≥ i at upper_index(i, k)
  Scalar f[N];
  Scalar a[K];          // the rows' coefficients over their spans, one row after another
  Scalar lbA[kRowSlots];
  Scalar ubA[kRowSlots];
  Scalar lb[N];
  Scalar ub[N];
  using RowIndex = IndexUpTo<(K > N ? K : N)>;  // (row_start ≤ K, row_begin and row_end ≤ N)
  RowIndex row_begin[kRowSlots];
  RowIndex row_end[kRowSlots];
  RowIndex row_start[kRowSlots];
  // With kSoftRows: row r is soft when 0 < row_penalty[r] < kQpInfinity. Each side then costs
  // row_penalty[r]·v + row_quadratic[r]·v² for its violation v ≥ 0 instead of being a constraint
  // (see SOFT ROWS above). A penalty of 0 (or ≥ kQpInfinity) keeps the row hard.
  Scalar row_penalty[kSoftSlots];
  Scalar row_quadratic[kSoftSlots];
  // row_mirror[r]: row r has row r − 1's span and shares its stored values (qp_pack_rows gives
  // it the same row_start), except that its coefficient in its first column, row_begin[r], is
  // the stored one negated. The two sides of a row with a shared slack s in its first column,
  // aᵀx − s ≤ ub and aᵀx + s ≥ lb, so keep a once; the solver also forms their values from one
  // sum. Never set for row 0.
  bool row_mirror[kRowSlots] = {};

  // Row i of the upper triangle starts after rows 0 … i−1 (N, N−1, … values).
  static constexpr int upper_index(int i, int k) { return i * (2 * N - i - 1) / 2 + k; }
  Scalar& h(int i, int k) { return i <= k ? H[upper_index(i, k)] : H[upper_index(k, i)]; }
  Scalar h(int i, int k) const { return i <= k ? H[upper_index(i, k)] : H[upper_index(k, i)]; }
  // The storage of A[r][c] for a column c inside the span of row r (after qp_pack_rows). A
  // mirror row's is row r − 1's: write that row's coefficients (the first one unnegated).
  Scalar& coefficient(int r, int c) { return a[row_start[r] + c - row_begin[r]]; }
  // A[r][c] for a column c inside the span of row r, a mirror row's first one negated.
  Scalar coefficient(int r, int c) const {
    const Scalar stored = a[row_start[r] + c - row_begin[r]];
    return row_mirror[r] && c == row_begin[r] ? -stored : stored;
  }
  // A[r][c] for any column c (zero outside the span).
  Scalar a_at(int r, int c) const { return c >= row_begin[r] && c < row_end[r] ? coefficient(r, c) : Scalar(0); }
  // Whether a mirror row r can mirror the row before: there is one, with the same span.
  bool mirror_fits(int r) const { return r > 0 && row_begin[r] == row_begin[r - 1] && row_end[r] == row_end[r - 1]; }
};

// Places the rows one after another from their spans, a mirror row on the row before it, and
// zeroes their coefficients. Returns false if a span is not within [0, N), a mirror row's span
// is not the row before's (or row 0 is a mirror), or the rows need more than K values.
template <int N, int M, int K, bool S>
bool qp_pack_rows(DenseQp<N, M, K, S>& qp) {
  int next = 0;
  for (int r = 0; r < M; ++r) {
    const int b = qp.row_begin[r], e = qp.row_end[r];
    if (qp.row_mirror[r]) {
      if (!qp.mirror_fits(r)) return false;
      qp.row_start[r] = qp.row_start[r - 1];
      continue;
    }
    if (b < 0 || e < b || e > N || next + (e - b) > K) return false;
    qp.row_start[r] = static_cast<typename DenseQp<N, M, K, S>::RowIndex>(next);
    next += e - b;
  }
  for (int k = 0; k < next; ++k) qp.a[k] = Scalar(0);
  return true;
}

// QpWorkspace::row_values: whether row_value() holds nothing, aᵣᵀx computed from x, or values
// moved along with x since (equal to it up to the rounding of the moves).
enum : unsigned char { kRowValuesNone = 0, kRowValuesComputed = 1, kRowValuesMoved = 2 };

// All solver memory. Keep it between calls: it carries the warm-start active set.
// kSteepestEdge: after kSteepestEdgeAfter changes, choose by sₖ/‖J₂ᵀnₖ‖ (STEEPEST EDGE), with
// one more Scalar per group for its weights and one per row for the row values.
template <int N, int M, bool kSoftRows = false, bool kSteepestEdge = false>
struct QpWorkspace {
  static constexpr int kGroups = M + N;  // rows, then bounds
  static constexpr int kTriangle = N * (N + 1) / 2;
  static constexpr int kSoftSlots = kSoftRows && M > 0 ? M : 1;
  static constexpr int kSoftVectors = kSoftRows ? N : 1;
  static constexpr int kSoftTriangle = kSoftRows ? kTriangle : 1;
  Scalar Jt[N][N];        // Jᵀ: row i is column i of J = L⁻ᵀQ (once formed, see LAZY J)
  // R (upper triangular, active_count columns) column by column: Rᵢⱼ (i ≤ j) at j(j+1)/2 + i.
  // While factorising, and while J is implicit, it holds U = Lᵀ row by row instead
  // (DenseQp::upper_index, 1/Lᵢᵢ on the diagonal).
  Scalar R[kTriangle];
  Scalar x[N];            // current primal iterate
  Scalar u[N];            // multipliers (≥ 0) of the active constraints, in R order
  Scalar d[N];            // Jᵀ n_p
  Scalar z[N];            // primal direction
  Scalar r[N];            // dual direction
  Scalar work[N];         // scratch (residuals)
  Scalar x_trial[N];      // refinement candidate
  Scalar u_trial[N];      // refinement candidate
  // J held as L⁻ᵀ·P₀D₀·…·P_{t−1}D_{t−1} until it is needed whole (see LAZY J): reflector k is
  // Pₖ = I − βₖvₖvₖᵀ on entries reflector_start[k] … n−1, Dₖ negates entry reflector_start[k]
  // where reflector_flip[k]. Meanwhile R holds U = Lᵀ and the active set's R is in R_lazy.
  static constexpr int kLazyReflectors = N >= 24 ? 2 : 0;
  static constexpr int kLazySlots = kLazyReflectors > 0 ? kLazyReflectors : 1;
  Scalar reflector[kLazySlots][N];
  Scalar reflector_beta[kLazySlots];
  Scalar R_lazy[kLazySlots * (kLazySlots + 1) / 2];
  int active[N];          // constraint ids of the active set, in R order
  int active_count;
  signed char group_side[kGroups];  // 0 inactive, 1 lower side active, 2 upper side active
  int previous_active[N];   // final active set of the last solve (warm start)
  int previous_count;       // -1 or 0: no warm start available
  int reflector_start[kLazySlots];
  int reflector_flip[kLazySlots];
  int lazy_count;  // reflectors in use; −1: J is explicit in Jt
  // Soft rows only: the sides saturated at the end of the last solve (0 none, 1 lower, 2 upper),
  // which the next solve starts from; the effective linear term f_eff and, once a row with a
  // quadratic weight saturates, the effective Hessian H_eff of the current saturation.
  signed char saturated[kSoftSlots];
  Scalar f_eff[kSoftVectors];
  Scalar H_eff[kSoftTriangle];
  // Steepest edge only: ‖J₂ᵀnₖ‖² per group while edge_valid, updated with every addition and
  // drop from the first computation on; after them, within one iterate(), aᵣᵀx of every row r
  // (row_value()), which step 1 reads instead of computing it, moved with x by the additions'
  // weight update (see STEEPEST EDGE, row values). One array, so that a workspace without the
  // rule keeps a single slot.
  static constexpr int kEdgeSlots = kSteepestEdge ? kGroups + M : 1;
  Scalar edge_weight[kEdgeSlots];
  Scalar* row_value() { return edge_weight + kGroups; }  // (steepest edge only)
  const Scalar* row_value() const { return edge_weight + kGroups; }
  bool edge_valid;
  unsigned char row_values;  // kRowValuesNone, kRowValuesComputed (from x) or kRowValuesMoved
};

template <int N, int M>
struct QpResult {
  static constexpr int kRowSlots = M > 0 ? M : 1;
  Scalar x[N];
  Scalar y_rows[kRowSlots];
  Scalar y_bounds[N];
  int iterations;          // add + drop steps
  int active_count;
  Scalar objective;        // ½xᵀHx + fᵀx
  Scalar primal_residual;  // max bound / row violation
  Scalar dual_residual;    // ‖Hx + f + Aᵀy_rows + y_bounds‖∞
};

// Implementation details, gathered in a class template so that nothing but the API above is
// visible at namespace scope.
template <int N, int M, int K = (M > 0 ? M : 1) * N, bool kSoftRows = false, bool kSteepestEdge = false>
struct QpDualActiveSet {
  using Qp = DenseQp<N, M, K, kSoftRows>;
  using Workspace = QpWorkspace<N, M, kSoftRows, kSteepestEdge>;
  using Result = QpResult<N, M>;

  static constexpr Scalar kEpsilon =
      sizeof(Scalar) <= 4 ? Scalar(1.1920929e-07) : Scalar(2.220446049250313e-16);
  // Relative Cholesky pivot threshold: pivot ≤ kPivot · Hᵢᵢ ⇒ not positive definite.
  static constexpr Scalar kPivot = Scalar(100) * kEpsilon;
  // Linear dependence of a new normal on the active ones: ‖d₂‖ ≤ kDependence · ‖d‖.
  static constexpr Scalar kDependence = sizeof(Scalar) <= 4 ? Scalar(3e-5) : Scalar(1e-10);
  static constexpr Scalar kDefaultTolerance = sizeof(Scalar) <= 4 ? Scalar(1e-5) : Scalar(1e-9);
  // √ε: the final stationarity check asks for x to about half the digits (see kkt_met).
  static constexpr Scalar kSqrtEpsilon = sizeof(Scalar) <= 4 ? Scalar(3.4526698e-04) : Scalar(1.4901161193847656e-08);

  static Scalar abs(Scalar v) { return std::fabs(v); }
  static Scalar max(Scalar a, Scalar b) { return a > b ? a : b; }
  static Scalar min(Scalar a, Scalar b) { return a < b ? a : b; }
  static bool finite_bound(Scalar v) { return v > -kQpInfinity && v < kQpInfinity; }
  static bool is_nan(Scalar v) { return std::isnan(v); }
  // `M > 0 &&` makes the row branch a compile-time dead branch when the QP has no rows.
  static constexpr bool is_row(int group) { return M > 0 && group < M; }

  // Constraint ids (see SOFT ROWS): k = 2·group + side, and kReversed + k for the reversal of a
  // saturated soft row's side k (normal −nₖ, bound −bₖ). Without soft rows no id is reversed and
  // every branch below on it is a compile-time constant.
  static constexpr int kReversed = 2 * (M + N);
  static constexpr bool is_reversed(int id) { return kSoftRows && id >= kReversed; }
  static constexpr int base_of(int id) { return is_reversed(id) ? id - kReversed : id; }
  static constexpr int group_of(int id) { return base_of(id) >> 1; }
  static constexpr int side_of(int id) { return base_of(id) & 1; }
  // nₖ = +a (lower side, or the reversal of an upper side) or −a.
  static constexpr bool negated(int id) { return (side_of(id) == 1) != is_reversed(id); }
  static constexpr Scalar normal_sign(int id) { return negated(id) ? Scalar(-1) : Scalar(1); }

  static bool is_soft(const Qp& qp, int group) {
    if constexpr (kSoftRows) {
      return is_row(group) && qp.row_penalty[group] > Scalar(0) && qp.row_penalty[group] < kQpInfinity;
    } else {
      (void)qp;
      (void)group;
      return false;
    }
  }
  static Scalar penalty_of(const Qp& qp, int group) {
    if constexpr (kSoftRows) return qp.row_penalty[group];
    (void)qp;
    (void)group;
    return Scalar(0);
  }
  static Scalar quadratic_of(const Qp& qp, int group) {
    if constexpr (kSoftRows) return qp.row_quadratic[group] > Scalar(0) ? qp.row_quadratic[group] : Scalar(0);
    (void)qp;
    (void)group;
    return Scalar(0);
  }
  // The upper limit ρ of constraint id's multiplier: a soft row's side or its reversal.
  static bool cap_of(const Qp& qp, int id, Scalar& cap) {
    if (!kSoftRows || !is_soft(qp, group_of(id))) return false;
    cap = penalty_of(qp, group_of(id));
    return true;
  }
  static int saturated_side(const Workspace& ws, int group) {
    if constexpr (kSoftRows) return is_row(group) ? ws.saturated[group] : 0;
    (void)ws;
    (void)group;
    return 0;
  }
  // The linear term and Hessian of the current subproblem: f and H, or f_eff and H_eff.
  struct Objective {
    const Scalar* H;
    const Scalar* f;
  };

  // The active-set size, provably within [0, N] (for the compiler's bounds analysis).
  static int active_size(const Workspace& ws) {
    return ws.active_count < 0 ? 0 : (ws.active_count > N ? N : ws.active_count);
  }
  static int clamp(int v, int lo, int hi) { return v < lo ? lo : (v > hi ? hi : v); }

  // Row r's coefficients: column begin is `first` (a mirror row's stored value negated, 0 for an
  // empty row), columns begin + 1 … begin + length − 1 are values[1 … length). Clamped so that
  // even an inconsistent layout (rejected by layout_is_valid) is never read out of bounds.
  struct Row {
    int begin;
    int length;
    const Scalar* values;
    Scalar first;
  };
  static Row row_of(const Qp& qp, int r) {
    const int b = clamp(qp.row_begin[r], 0, N);
    const int e = clamp(qp.row_end[r], b, N);
    const int start = clamp(qp.row_start[r], 0, K);
    const int length = clamp(e - b, 0, K - start);
    const Scalar stored = length > 0 ? qp.a[start] : Scalar(0);
    return {b, length, qp.a + start, qp.row_mirror[r] ? -stored : stored};
  }

  // Row i of a row-packed upper triangle (H, or U while factorising), indexable by column k ≥ i.
  static const Scalar* upper_row(const Scalar* packed, int i) { return packed + Qp::upper_index(i, i) - i; }
  static Scalar* upper_row(Scalar* packed, int i) { return packed + Qp::upper_index(i, i) - i; }
  // J not formed yet (LAZY J): R is then in R_lazy.
  static bool lazy(const Workspace& ws) { return Workspace::kLazyReflectors > 0 && ws.lazy_count >= 0; }
  // Column j of R (rows 0 … j).
  static const Scalar* r_column(const Workspace& ws, int j) { return (lazy(ws) ? ws.R_lazy : ws.R) + j * (j + 1) / 2; }
  static Scalar* r_column(Workspace& ws, int j) { return (lazy(ws) ? ws.R_lazy : ws.R) + j * (j + 1) / 2; }

  // --- constraint primitives ---------------------------------------------------------------

  // aᵣᵀv without the first column's product: the part a mirror row shares with its row r − 1.
  // Four partial sums: one would make every product wait for the previous addition.
  static Scalar rest_dot(const Row& row, const Scalar* v) {
    const Scalar* x = v + row.begin;
    Scalar s0 = Scalar(0), s1 = Scalar(0), s2 = Scalar(0), s3 = Scalar(0);
    int t = 1;
    for (; t + 4 <= row.length; t += 4) {
      s0 += row.values[t] * x[t];
      s1 += row.values[t + 1] * x[t + 1];
      s2 += row.values[t + 2] * x[t + 2];
      s3 += row.values[t + 3] * x[t + 3];
    }
    for (; t < row.length; ++t) s0 += row.values[t] * x[t];
    return (s0 + s1) + (s2 + s3);
  }
  // aᵣᵀv from the shared part: the first column's product is added last, so that a value formed
  // from row r − 1's rest_dot is the one row_dot gives.
  static Scalar row_value_from(const Row& row, Scalar rest, const Scalar* v) {
    return row.length > 0 ? rest + row.first * v[row.begin] : rest;
  }
  static Scalar row_dot(const Qp& qp, int r, const Scalar* v) {
    const Row row = row_of(qp, r);
    return row_value_from(row, rest_dot(row, v), v);
  }

  // y = Hx from the packed upper triangle, or with kAbsolute y = |H||x| (Σₖ |Hᵢₖxₖ| per row, the
  // size of the terms that cancel in a residual). Row i of the triangle is used twice: as column
  // i of the lower triangle, yₖ += Hᵢₖxᵢ for k ≥ i (an axpy), and as the strict upper part of row
  // i, yᵢ += Σₖ>ᵢ Hᵢₖxₖ (a dot product, four rows at a time for four independent sums).
  template <bool kAbsolute>
  static void multiply_h(const Scalar* H, const Scalar* x, Scalar* y) {
    auto entry = [](Scalar v) { return kAbsolute ? abs(v) : v; };
    for (int k = 0; k < N; ++k) y[k] = Scalar(0);
    for (int i = 0; i < N; ++i) {
      const Scalar* h = upper_row(H, i);
      const Scalar xi = entry(x[i]);
      for (int k = i; k < N; ++k) y[k] += entry(h[k]) * xi;
    }
    int i = 0;
    if constexpr (N >= 4) {  // (for N < 4 the compiler cannot see that the block never runs)
      for (; i + 4 <= N; i += 4) {
        const Scalar *h0 = upper_row(H, i), *h1 = upper_row(H, i + 1);
        const Scalar *h2 = upper_row(H, i + 2), *h3 = upper_row(H, i + 3);
        Scalar s0 = Scalar(0), s1 = Scalar(0), s2 = Scalar(0), s3 = Scalar(0);
        for (int k = i + 1; k < i + 4; ++k) {  // the corner: row r has entries for k > r only
          const Scalar xk = entry(x[k]);
          s0 += entry(h0[k]) * xk;
          if (k >= i + 2) s1 += entry(h1[k]) * xk;
          if (k >= i + 3) s2 += entry(h2[k]) * xk;
        }
        for (int k = i + 4; k < N; ++k) {
          const Scalar xk = entry(x[k]);
          s0 += entry(h0[k]) * xk;
          s1 += entry(h1[k]) * xk;
          s2 += entry(h2[k]) * xk;
          s3 += entry(h3[k]) * xk;
        }
        y[i] += s0;
        y[i + 1] += s1;
        y[i + 2] += s2;
        y[i + 3] += s3;
      }
    }
    for (; i < N; ++i) {
      const Scalar* h = upper_row(H, i);
      Scalar s = Scalar(0);
      for (int k = i + 1; k < N; ++k) s += entry(h[k]) * entry(x[k]);
      y[i] += s;
    }
  }

  // out[i] = rows[i][b]·lead + Σ_{0 < t < length} rows[i][b + t]·v[t] for i ∈ [first, last)
  // (lead in place of v[0]: a mirror row's first coefficient; 0 for length 0). Four rows at a
  // time: four independent sums keep the FPU busy where one sum would wait on each addition.
  static void multiply_rows(const Scalar (*rows)[N], int first, int last, int b, int length, const Scalar* v,
                            Scalar lead, Scalar* out) {
    if (length <= 0) {
      for (int i = first; i < last; ++i) out[i] = Scalar(0);
      return;
    }
    const int e = b + length;
    int i = first;
    if constexpr (N >= 4) {  // (for N < 4 the compiler cannot see that the block never runs)
      for (; i + 4 <= last; i += 4) {
        Scalar s0 = rows[i][b] * lead, s1 = rows[i + 1][b] * lead;
        Scalar s2 = rows[i + 2][b] * lead, s3 = rows[i + 3][b] * lead;
        for (int k = b + 1; k < e; ++k) {
          const Scalar vk = v[k - b];
          s0 += rows[i][k] * vk;
          s1 += rows[i + 1][k] * vk;
          s2 += rows[i + 2][k] * vk;
          s3 += rows[i + 3][k] * vk;
        }
        out[i] = s0;
        out[i + 1] = s1;
        out[i + 2] = s2;
        out[i + 3] = s3;
      }
    }
    for (; i < last; ++i) {
      Scalar s = rows[i][b] * lead;
      for (int k = b + 1; k < e; ++k) s += rows[i][k] * v[k - b];
      out[i] = s;
    }
  }

  // v += weight · nₖ (nₖ = ±aᵣ for a row side, ±e_i for a bound, negated as the id says).
  static void add_normal(const Qp& qp, int id, Scalar weight, Scalar* v) {
    const int group = group_of(id);
    const Scalar w = negated(id) ? -weight : weight;
    if (is_row(group)) {
      const Row row = row_of(qp, group);
      if (row.length > 0) v[row.begin] += w * row.first;
      for (int t = 1; t < row.length; ++t) v[row.begin + t] += w * row.values[t];
    } else {
      v[group - M] += w;
    }
  }
  // nₖᵀv
  static Scalar normal_dot(const Qp& qp, int id, const Scalar* v) {
    const int group = group_of(id);
    const Scalar value = is_row(group) ? row_dot(qp, group, v) : v[group - M];
    return negated(id) ? -value : value;
  }

  // bₖ (only meaningful for finite sides)
  static Scalar base_rhs(const Qp& qp, int id) {
    const int group = group_of(id);
    const bool upper = side_of(id) == 1;
    if (is_row(group)) return upper ? -qp.ubA[group] : qp.lbA[group];
    return upper ? -qp.ub[group - M] : qp.lb[group - M];
  }
  static Scalar rhs(const Qp& qp, int id) { return is_reversed(id) ? -base_rhs(qp, id) : base_rhs(qp, id); }

  static bool side_exists(const Qp& qp, int id) {
    const int group = group_of(id);
    const bool upper = side_of(id) == 1;
    if (is_row(group)) return finite_bound(upper ? qp.ubA[group] : qp.lbA[group]);
    return finite_bound(upper ? qp.ub[group - M] : qp.lb[group - M]);
  }

  static Scalar slack(const Qp& qp, int id, const Scalar* x) { return normal_dot(qp, id, x) - rhs(qp, id); }

  // 1 / ‖a_r‖ (1 for a zero row): violations are compared per unit of distance. (The stored
  // values: a mirror row's sign does not change a square.)
  static Scalar row_scale(const Qp& qp, int r) {
    const Row row = row_of(qp, r);
    Scalar s = Scalar(0);
    for (int t = 0; t < row.length; ++t) s += row.values[t] * row.values[t];
    return s > Scalar(0) ? Scalar(1) / std::sqrt(s) : Scalar(1);
  }

  // --- setup -------------------------------------------------------------------------------

  // The rows lie inside [0, N) and inside the K stored values, and a mirror row shares the row
  // before's span and storage (qp_pack_rows guarantees it).
  static bool layout_is_valid(const Qp& qp) {
    for (int r = 0; r < M; ++r) {
      const int b = qp.row_begin[r], e = qp.row_end[r], start = qp.row_start[r];
      if (b < 0 || e < b || e > N || start < 0 || start > K - (e - b)) return false;
      if (qp.row_mirror[r] && !(qp.mirror_fits(r) && start == qp.row_start[r - 1])) return false;
    }
    return true;
  }

  // v·0 is ±0 for a finite v and NaN for ±∞ and NaN, so the products' sum is NaN exactly when
  // a value is not finite. Eight independent partial sums, without an early exit: a comparison
  // accumulated in one bool (or std::isfinite in a loop) makes each value wait for the previous
  // one (docs/benchmarks.md, "The finiteness check"); valid data, the usual case, is read to the
  // end anyway.
  static bool all_finite(const Scalar* v, int n) {
    Scalar s[8] = {};
    int k = 0;
    for (; k + 8 <= n; k += 8)
      for (int j = 0; j < 8; ++j) s[j] += v[k + j] * Scalar(0);
    for (; k < n; ++k) s[0] += v[k] * Scalar(0);
    return !is_nan(((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7])));
  }

  static bool data_is_valid(const Qp& qp) {
    if (!layout_is_valid(qp) || !all_finite(qp.f, N) || !all_finite(qp.H, Qp::kTriangle)) return false;
    for (int i = 0; i < N; ++i)
      if (is_nan(qp.lb[i]) || is_nan(qp.ub[i])) return false;
    for (int j = 0; j < M; ++j) {
      if (is_nan(qp.lbA[j]) || is_nan(qp.ubA[j])) return false;
      if constexpr (kSoftRows) {
        if (is_nan(qp.row_penalty[j]) || is_nan(qp.row_quadratic[j]) || !(qp.row_quadratic[j] < kQpInfinity)) return false;
      }
      if (qp.row_mirror[j]) continue;  // (row j − 1's values)
      const Row row = row_of(qp, j);
      if (!all_finite(row.values, row.length)) return false;
    }
    return true;
  }

  static bool bounds_are_consistent(const Qp& qp) {
    for (int i = 0; i < N; ++i)
      if (finite_bound(qp.lb[i]) && finite_bound(qp.ub[i]) && qp.lb[i] > qp.ub[i]) return false;
    for (int j = 0; j < M; ++j)
      if (finite_bound(qp.lbA[j]) && finite_bound(qp.ubA[j]) && qp.lbA[j] > qp.ubA[j]) return false;
    return true;
  }

  // H = L Lᵀ into U = Lᵀ in ws.R (row-packed upper triangle, the layout of H, with 1/Lᵢᵢ on the
  // diagonal: every later use multiplies by it), then, unless J stays lazy, Jt = L⁻¹, i.e.
  // J = L⁻ᵀ (invert_factor). Both loops are "right-looking": once a row is final it
  // updates every later row with a contiguous axpy, and pivots are taken four at a time so each
  // later row is read and written once per panel (a rank-4 update). The textbook dot-product forms are
  // several times slower here: their inner loops are reductions (a serial chain of additions the
  // compiler may not reorder) or update one row over and over (each pass waits for the last).
  static bool finish_factor_row(const Scalar* H, Scalar* U, int k, Scalar floor) {
    Scalar* u = upper_row(U, k);
    const Scalar h = upper_row(H, k)[k];
    const Scalar pivot = u[k];
    if (!(pivot > kPivot * abs(h)) || !(pivot > floor) || !(h > Scalar(0))) return false;
    const Scalar diagonal = std::sqrt(pivot);
    const Scalar inverse = Scalar(1) / diagonal;
    u[k] = inverse;
    for (int j = k + 1; j < N; ++j) u[j] *= inverse;
    return true;
  }

  // Row m of X = L⁻¹ from its accumulated updates: times 1/L[m][m].
  static void finish_inverse_row(Workspace& ws, Scalar inverse_pivot, int m) {
    if (m < 0 || m >= N) return;  // cannot happen; keeps indices provable
    for (int k = 0; k < m; ++k) ws.Jt[m][k] *= inverse_pivot;
    ws.Jt[m][m] = inverse_pivot;
  }

  // `floor`: QpSettings::pivot_floor, or 0. `expected_additions`: how many constraints the
  // solve will add at least (the warm start's, or those refactorize re-adds). J starts implicit
  // when the QP is large enough for reflectors and they would not run out at once (LAZY J).
  static bool factorize(const Scalar* H, Workspace& ws, Scalar floor = Scalar(0), int expected_additions = 0) {
    ws.lazy_count = -1;
    ws.edge_valid = false;  // a new J
    if (!cholesky(H, ws, floor)) return false;
    if (Workspace::kLazyReflectors > 0 && expected_additions <= Workspace::kLazyReflectors) ws.lazy_count = 0;
    else invert_factor(ws);
    return true;
  }

  static bool cholesky(const Scalar* H, Workspace& ws, Scalar floor) {
    constexpr int kPanel = 4;  // pivots per pass over the later rows
    Scalar* U = ws.R;
    for (int t = 0; t < Qp::kTriangle; ++t) U[t] = H[t];
    for (int k0 = 0; k0 < N; k0 += kPanel) {
      const int k1 = k0 + kPanel < N ? k0 + kPanel : N;
      // The panel's rows: each takes the panel rows above it, then is final.
      for (int k = k0; k < k1; ++k) {
        Scalar* uk = upper_row(U, k);
        for (int p = k0; p < k; ++p) {
          const Scalar* up = upper_row(U, p);
          const Scalar l = up[k];
          for (int j = k; j < N; ++j) uk[j] -= l * up[j];
        }
        if (!finish_factor_row(H, U, k, floor)) return false;
      }
      if constexpr (N > kPanel) {  // (later rows exist only after a full panel)
        if (k1 < N) {
          const Scalar *u0 = upper_row(U, k0), *u1 = upper_row(U, k0 + 1);
          const Scalar *u2 = upper_row(U, k0 + 2), *u3 = upper_row(U, k0 + 3);
          for (int i = k1; i < N; ++i) {
            Scalar* ui = upper_row(U, i);
            const Scalar l0 = u0[i], l1 = u1[i], l2 = u2[i], l3 = u3[i];
            for (int j = i; j < N; ++j) ui[j] -= (l0 * u0[j] + l1 * u1[j]) + (l2 * u2[j] + l3 * u3[j]);
          }
        }
      }
    }
    return true;
  }

  // Jt = X = L⁻¹ from U in ws.R (lower triangular, row p nonzero in columns 0 … p):
  // X[i][:] −= L[i][p] X[p][:] for every i > p once row p is final, with L[i][p] = U[p][i];
  // again a panel of rows at a time.
  static void invert_factor(Workspace& ws) {
    constexpr int kPanel = 4;
    const Scalar* U = ws.R;
    for (int i = 0; i < N; ++i)
      for (int k = 0; k < N; ++k) ws.Jt[i][k] = Scalar(0);
    for (int m0 = 0; m0 < N; m0 += kPanel) {
      const int m1 = m0 + kPanel < N ? m0 + kPanel : N;
      for (int m = m0; m < m1; ++m) {
        for (int p = m0; p < m; ++p) {
          const Scalar l = upper_row(U, p)[m];
          for (int k = 0; k <= p; ++k) ws.Jt[m][k] -= l * ws.Jt[p][k];
        }
        finish_inverse_row(ws, upper_row(U, m)[m], m);
      }
      if constexpr (N > kPanel) {
        if (m1 < N) {
          const Scalar *x0 = ws.Jt[m0], *x1 = ws.Jt[m0 + 1], *x2 = ws.Jt[m0 + 2], *x3 = ws.Jt[m0 + 3];
          const Scalar *u0 = upper_row(U, m0), *u1 = upper_row(U, m0 + 1);
          const Scalar *u2 = upper_row(U, m0 + 2), *u3 = upper_row(U, m0 + 3);
          for (int i = m1; i < N; ++i) {
            Scalar* xi = ws.Jt[i];
            const Scalar l0 = u0[i], l1 = u1[i], l2 = u2[i], l3 = u3[i];
            for (int k = 0; k <= m0; ++k) xi[k] -= (l0 * x0[k] + l1 * x1[k]) + (l2 * x2[k] + l3 * x3[k]);
            // the corner: column k is nonzero only in the panel rows p ≥ k
            xi[m0 + 1] -= (l1 * x1[m0 + 1] + l2 * x2[m0 + 1]) + l3 * x3[m0 + 1];
            xi[m0 + 2] -= l2 * x2[m0 + 2] + l3 * x3[m0 + 2];
            xi[m0 + 3] -= l3 * x3[m0 + 3];
          }
        }
      }
    }
  }

  // --- lazy J: products with J = L⁻ᵀQ without forming it (see LAZY J) ---------------------

  // v ← L⁻¹v (forward substitution by columns of L, i.e. rows of U); v is zero before `begin`.
  // Four columns at a time: their 4×4 block first, then one rank-4 pass over the later entries
  // (one column at a time, each step would wait on the last one's update of the next entry).
  static void solve_lower(const Workspace& ws, Scalar* v, int begin) {
    int p = begin < 0 ? 0 : begin;
    if constexpr (N >= 4) {
      for (; p + 4 <= N; p += 4) {
        const Scalar *u0 = upper_row(ws.R, p), *u1 = upper_row(ws.R, p + 1);
        const Scalar *u2 = upper_row(ws.R, p + 2), *u3 = upper_row(ws.R, p + 3);
        const Scalar y0 = v[p] * u0[p];
        const Scalar y1 = (v[p + 1] - u0[p + 1] * y0) * u1[p + 1];
        const Scalar y2 = (v[p + 2] - u0[p + 2] * y0 - u1[p + 2] * y1) * u2[p + 2];
        const Scalar y3 = (v[p + 3] - u0[p + 3] * y0 - u1[p + 3] * y1 - u2[p + 3] * y2) * u3[p + 3];
        v[p] = y0;
        v[p + 1] = y1;
        v[p + 2] = y2;
        v[p + 3] = y3;
        for (int i = p + 4; i < N; ++i) v[i] -= (u0[i] * y0 + u1[i] * y1) + (u2[i] * y2 + u3[i] * y3);
      }
    }
    for (; p < N; ++p) {
      const Scalar* up = upper_row(ws.R, p);
      const Scalar yp = v[p] * up[p];
      v[p] = yp;
      for (int i = p + 1; i < N; ++i) v[i] -= up[i] * yp;
    }
  }

  // v ← L⁻ᵀv = U⁻¹v (back substitution by rows of U). Four rows at a time from the bottom: their
  // products with the known entries are four independent sums, then their 4×4 block.
  static void solve_upper(const Workspace& ws, Scalar* v) {
    int i = N - 1;
    const int tail = N % 4;  // the bottom rows, one at a time
    for (int t = 0; t < tail; ++t, --i) {
      const Scalar* ui = upper_row(ws.R, i);
      Scalar s = Scalar(0);
      for (int j = i + 1; j < N; ++j) s += ui[j] * v[j];
      v[i] = (v[i] - s) * ui[i];
    }
    if constexpr (N >= 4) {
      for (; i >= 3; i -= 4) {
        const int a = i - 3;
        const Scalar *u0 = upper_row(ws.R, a), *u1 = upper_row(ws.R, a + 1);
        const Scalar *u2 = upper_row(ws.R, a + 2), *u3 = upper_row(ws.R, a + 3);
        Scalar s0 = Scalar(0), s1 = Scalar(0), s2 = Scalar(0), s3 = Scalar(0);
        for (int j = a + 4; j < N; ++j) {
          const Scalar vj = v[j];
          s0 += u0[j] * vj;
          s1 += u1[j] * vj;
          s2 += u2[j] * vj;
          s3 += u3[j] * vj;
        }
        const Scalar x3 = (v[a + 3] - s3) * u3[a + 3];
        const Scalar x2 = (v[a + 2] - s2 - u2[a + 3] * x3) * u2[a + 2];
        const Scalar x1 = (v[a + 1] - s1 - u1[a + 2] * x2 - u1[a + 3] * x3) * u1[a + 1];
        const Scalar x0 = (v[a] - s0 - u0[a + 1] * x1 - u0[a + 2] * x2 - u0[a + 3] * x3) * u0[a];
        v[a] = x0;
        v[a + 1] = x1;
        v[a + 2] = x2;
        v[a + 3] = x3;
      }
    }
  }

  // v ← Pₖv = v − βₖvₖ(vₖᵀv) over entries reflector_start[k] … n−1.
  static void reflect(const Workspace& ws, int k, Scalar* v) {
    const int start = ws.reflector_start[k];
    const Scalar* w = ws.reflector[k];
    Scalar s0 = Scalar(0), s1 = Scalar(0);
    int i = start;
    for (; i + 2 <= N; i += 2) {
      s0 += w[i] * v[i];
      s1 += w[i + 1] * v[i + 1];
    }
    for (; i < N; ++i) s0 += w[i] * v[i];
    const Scalar scale = ws.reflector_beta[k] * (s0 + s1);
    if (!(abs(scale) > Scalar(0))) return;
    for (int j = start; j < N; ++j) v[j] -= scale * w[j];
  }

  // v ← Qᵀv = D_{t−1}P_{t−1} … D₀P₀ v
  static void apply_qt(const Workspace& ws, Scalar* v) {
    for (int k = 0; k < ws.lazy_count; ++k) {
      reflect(ws, k, v);
      if (ws.reflector_flip[k]) v[ws.reflector_start[k]] = -v[ws.reflector_start[k]];
    }
  }

  // v ← Qv = P₀D₀ … P_{t−1}D_{t−1} v
  static void apply_q(const Workspace& ws, Scalar* v) {
    for (int k = ws.lazy_count - 1; k >= 0; --k) {
      if (ws.reflector_flip[k]) v[ws.reflector_start[k]] = -v[ws.reflector_start[k]];
      reflect(ws, k, v);
    }
  }

  // Jt ← P Jt for P = I − βvvᵀ with v zero before `start`, given the combination w = vᵀJt of its
  // rows (J v): rows start … n−1 take −βvᵢw. add_constraint and materialize both reflect this way.
  static void reflect_jt_rows(Workspace& ws, int start, Scalar beta, const Scalar* v, const Scalar* w) {
    for (int i = start; i < N; ++i) {
      const Scalar scale = beta * v[i];
      if (!(abs(scale) > Scalar(0))) continue;
      for (int k = 0; k < N; ++k) ws.Jt[i][k] -= scale * w[k];
    }
  }

  static void negate_jt_row(Workspace& ws, int i) {
    for (int k = 0; k < N; ++k) ws.Jt[i][k] = -ws.Jt[i][k];
  }

  // Form Jt = Qᵀ L⁻¹ and move the active set's R into ws.R: J is explicit from here on. Uses
  // ws.x_trial as scratch (free outside refinement).
  static void materialize(Workspace& ws) {
    if (!lazy(ws)) return;
    invert_factor(ws);
    Scalar* combination = ws.x_trial;
    for (int k = 0; k < ws.lazy_count; ++k) {  // Jt ← DₖPₖ Jt, rows start … n−1
      const int start = ws.reflector_start[k];
      const Scalar* w = ws.reflector[k];
      const Scalar beta = ws.reflector_beta[k];
      if (abs(beta) > Scalar(0)) {
        for (int c = 0; c < N; ++c) combination[c] = Scalar(0);
        for (int i = start; i < N; ++i) {
          const Scalar wi = w[i];
          if (!(abs(wi) > Scalar(0))) continue;
          for (int c = 0; c < N; ++c) combination[c] += wi * ws.Jt[i][c];  // vₖᵀJt
        }
        reflect_jt_rows(ws, start, beta, w, combination);
      }
      if (ws.reflector_flip[k]) negate_jt_row(ws, start);
    }
    // q = lazy_count ≤ kLazySlots here (each implicit step is an addition); the bound keeps it provable
    const int q = active_size(ws) < Workspace::kLazySlots ? active_size(ws) : Workspace::kLazySlots;
    for (int t = 0; t < q * (q + 1) / 2; ++t) ws.R[t] = ws.R_lazy[t];
    ws.lazy_count = -1;
  }

  // x = −H⁻¹f = −J Jᵀ f = −Σᵢ (Jtᵢ·f) Jtᵢ
  static void unconstrained_minimizer(const Scalar* f, Workspace& ws) {
    if (lazy(ws)) {  // x = −L⁻ᵀL⁻¹f
      for (int k = 0; k < N; ++k) ws.x[k] = f[k];
      solve_lower(ws, ws.x, 0);
      solve_upper(ws, ws.x);
      for (int k = 0; k < N; ++k) ws.x[k] = -ws.x[k];
      return;
    }
    for (int k = 0; k < N; ++k) ws.x[k] = Scalar(0);
    for (int i = 0; i < N; ++i) {
      Scalar w = Scalar(0);
      for (int k = 0; k <= i; ++k) w += ws.Jt[i][k] * f[k];  // Jt = L⁻¹ is lower triangular
      for (int k = 0; k <= i; ++k) ws.x[k] -= w * ws.Jt[i][k];
    }
  }

  // --- step 1: choose a violated constraint --------------------------------------------------

  // The violation accepted on a side with bound b, as a distance (violation / ‖aᵣ‖ for a row):
  // tol·(1 + |b| / ‖aᵣ‖), so that a bound of 1e6 is not held to 1e-9 (rounding alone exceeds
  // that), and a QP whose rows or objective are rescaled stops at the same point.
  static Scalar tolerance_at(Scalar tol, Scalar bound) { return tol * (Scalar(1) + abs(bound)); }
  static bool violated_beyond_tolerance(const Qp& qp, int group, Scalar violation, Scalar bound, Scalar tol) {
    const Scalar distance_scale = is_row(group) ? row_scale(qp, group) : Scalar(1);
    return violation * distance_scale > tolerance_at(tol, bound * distance_scale);
  }

  // What step 1 maximises over the violated sides: the violation over ‖nₖ‖ (a distance), or,
  // while the steepest-edge weights are kept, its square over wₖ = ‖J₂ᵀnₖ‖². A weight that
  // cancellation left below ε‖nₖ‖² counts as that.
  static Scalar priority(const Workspace& ws, int group, Scalar violation, Scalar distance_scale) {
    if constexpr (kSteepestEdge) {
      if (ws.edge_valid) {
        const Scalar floor = kEpsilon / (distance_scale * distance_scale);
        return violation * violation / max(ws.edge_weight[group], floor);
      }
    }
    return violation * distance_scale;
  }

  // Step 1's running choice: id replaces the best candidate so far if its priority is higher.
  static void consider(Scalar candidate_priority, int id, Scalar& best_priority, int& best) {
    if (candidate_priority > best_priority) {
      best_priority = candidate_priority;
      best = id;
    }
  }

  // The rows whose aᵣᵀx the full scan of choose() reads: inactive, not saturated, with a finite
  // side. (The active sides are checked by kkt_met, a saturated side through its reversal.)
  static bool scanned_row(const Qp& qp, const Workspace& ws, int r) {
    return ws.group_side[r] == 0 && saturated_side(ws, r) == 0 && (finite_bound(qp.lbA[r]) || finite_bound(qp.ubA[r]));
  }

  // `margin` (optional) receives, when no side is violated beyond its tolerance, the smallest
  // distance by which x can move before one is: tol for a side not violated at all (its
  // threshold is at least tol away), less for a side violated within its tolerance.
  // `values` (optional) receives aᵣᵀx of every scanned_row() r when the scan runs to the end.
  // kKeptRowValues: read aᵣᵀx from ws.row_value() instead of computing it (steepest edge only).
  template <bool kKeptRowValues = false>
  static int choose(const Qp& qp, const QpSettings& settings, const Workspace& ws, Scalar tol,
                    Scalar* margin = nullptr, Scalar* values = nullptr) {
    if (settings.warm_start && ws.previous_count > 0 && !(kSteepestEdge && ws.edge_valid)) {
      for (int a = 0; a < ws.previous_count; ++a) {
        const int id = ws.previous_active[a];
        if (id < 0 || id >= (kSoftRows ? 2 : 1) * kReversed) continue;  // defensive: stale or uninitialised memory
        const int group = group_of(id);
        if (ws.group_side[group] != 0 || !side_exists(qp, id)) continue;
        // a reversal is a candidate exactly while its side is saturated, the side itself only while not
        if (saturated_side(ws, group) != (is_reversed(id) ? side_of(id) + 1 : 0)) continue;
        if (is_reversed(id) && quadratic_of(qp, group) > Scalar(0)) continue;
        const Scalar s = slack(qp, id, ws.x);
        if (s < Scalar(0) && violated_beyond_tolerance(qp, group, -s, rhs(qp, id), tol)) return id;
      }
    }
    int best = -1;
    Scalar best_priority = Scalar(0);
    Scalar closest = tol;
    int rest_row = -1;       // the row whose rest_dot() at x is in `rest`
    Scalar rest = Scalar(0);
    for (int group = 0; group < M + N; ++group) {
      if (ws.group_side[group] != 0) continue;  // an active group's other side cannot be violated
      if constexpr (kSoftRows) {
        // A saturated side: only its reversal (the row back inside its bound) can be violated.
        const int saturated = saturated_side(ws, group);
        if (saturated != 0 && quadratic_of(qp, group) > Scalar(0)) continue;  // see leave_quadratic_saturation
        if (saturated != 0) {
          const int id = kReversed + 2 * group + saturated - 1;
          const Scalar s = slack(qp, id, ws.x);
          if (s < Scalar(0)) {
            const Scalar distance_scale = row_scale(qp, group);
            const Scalar threshold = tolerance_at(tol, rhs(qp, id) * distance_scale);
            if (-s * distance_scale > threshold) consider(priority(ws, group, -s, distance_scale), id, best_priority, best);
            closest = min(closest, threshold + s * distance_scale);
          }
          continue;
        }
      }
      const bool row = is_row(group);
      const Scalar lower = row ? qp.lbA[group] : qp.lb[group - M];
      const Scalar upper = row ? qp.ubA[group] : qp.ub[group - M];
      const bool has_lower = finite_bound(lower), has_upper = finite_bound(upper);
      if (!has_lower && !has_upper) continue;
      // One row product serves both sides: s(lower) = aᵀx − lbA, s(upper) = ubA − aᵀx; and a
      // mirror row just after the row it mirrors takes that row's rest_dot() (one sum for the
      // two sides of a slack row). With kKeptRowValues the kept aᵣᵀx (STEEPEST EDGE, row values).
      Scalar value;
      if (!row) {
        value = ws.x[group - M];
      } else if constexpr (kKeptRowValues) {
        value = ws.row_value()[group];
      } else {
        const Row rw = row_of(qp, group);
        if (!(qp.row_mirror[group] && rest_row == group - 1)) rest = rest_dot(rw, ws.x);
        rest_row = group;
        value = row_value_from(rw, rest, ws.x);
      }
      if (row && values) values[group] = value;
      const bool below_at_all = has_lower && lower - value > Scalar(0);
      const bool above_at_all = has_upper && value - upper > Scalar(0);
      if (!below_at_all && !above_at_all) continue;
      const Scalar distance_scale = row ? row_scale(qp, group) : Scalar(1);  // only for violated rows
      const Scalar below_margin = tolerance_at(tol, lower * distance_scale) - (lower - value) * distance_scale;
      const Scalar above_margin = tolerance_at(tol, upper * distance_scale) - (value - upper) * distance_scale;
      const bool below = below_at_all && below_margin < Scalar(0);
      const bool above = above_at_all && above_margin < Scalar(0);
      if (!below && !above) {
        closest = min(closest, below_at_all ? below_margin : above_margin);
        continue;
      }
      if (below) consider(priority(ws, group, lower - value, distance_scale), 2 * group, best_priority, best);
      if (above) consider(priority(ws, group, value - upper, distance_scale), 2 * group + 1, best_priority, best);
    }
    if (margin) *margin = best < 0 ? closest : Scalar(0);
    return best;
  }

  // --- step 2: d = Jᵀn_p, z = J₂d₂, r = R⁻¹d₁ ----------------------------------------------

  static void compute_d(const Qp& qp, Workspace& ws, int id) {
    const int group = group_of(id);
    const Scalar sign = normal_sign(id);
    if (lazy(ws)) {  // d = Qᵀ(L⁻¹n_p), the substitution from the normal's first nonzero
      for (int i = 0; i < N; ++i) ws.d[i] = Scalar(0);
      add_normal(qp, id, Scalar(1), ws.d);
      solve_lower(ws, ws.d, is_row(group) ? row_of(qp, group).begin : group - M);
      apply_qt(ws, ws.d);
      return;
    }
    if (is_row(group)) {
      const Row row = row_of(qp, group);
      multiply_rows(ws.Jt, 0, N, row.begin, row.length, row.values, row.first, ws.d);
      if (negated(id))
        for (int i = 0; i < N; ++i) ws.d[i] = -ws.d[i];
    } else {
      const int var = group - M;
      for (int i = 0; i < N; ++i) ws.d[i] = sign * ws.Jt[i][var];
    }
  }

  static void compute_z(Workspace& ws) {
    const int q = ws.active_count;
    if (lazy(ws)) {  // z = L⁻ᵀQ[0; d₂]
      for (int k = 0; k < N; ++k) ws.z[k] = k < q ? Scalar(0) : ws.d[k];
      apply_q(ws, ws.z);
      solve_upper(ws, ws.z);
      return;
    }
    for (int k = 0; k < N; ++k) ws.z[k] = Scalar(0);
    for (int i = q; i < N; ++i) {
      const Scalar di = ws.d[i];
      if (!(abs(di) > Scalar(0))) continue;
      for (int k = 0; k < N; ++k) ws.z[k] += di * ws.Jt[i][k];
    }
  }

  // Solve R v = rhs (back substitution, a column of R at a time) for the leading q×q block;
  // rhs and v may alias.
  static void solve_r(const Workspace& ws, const Scalar* rhs_in, Scalar* v) {
    const int q = active_size(ws);
    if (v != rhs_in)
      for (int i = 0; i < q; ++i) v[i] = rhs_in[i];
    for (int i = q - 1; i >= 0; --i) {
      const Scalar* column = r_column(ws, i);
      v[i] /= column[i];
      const Scalar vi = v[i];
      for (int k = 0; k < i; ++k) v[k] -= column[k] * vi;
    }
  }

  // Solve Rᵀ v = rhs (forward substitution); rhs and v may alias.
  static void solve_rt(const Workspace& ws, const Scalar* rhs_in, Scalar* v) {
    const int q = active_size(ws);
    for (int i = 0; i < q; ++i) {
      const Scalar* column = r_column(ws, i);
      Scalar s = rhs_in[i];
      for (int k = 0; k < i; ++k) s -= column[k] * v[k];
      v[i] = s / column[i];
    }
  }

  // --- Givens rotations ------------------------------------------------------------------------

  // (c, s, h) with h = √(a² + b²), c = a/h, s = b/h; returns false when a = b = 0.
  static bool givens(Scalar a, Scalar b, Scalar& c, Scalar& s, Scalar& h) {
    const Scalar aa = abs(a), bb = abs(b);
    if (aa > bb) {
      const Scalar t = bb / aa;
      h = aa * std::sqrt(Scalar(1) + t * t);
    } else if (bb > Scalar(0)) {
      const Scalar t = aa / bb;
      h = bb * std::sqrt(Scalar(1) + t * t);
    } else {
      c = Scalar(1);
      s = Scalar(0);
      h = Scalar(0);
      return false;
    }
    c = a / h;
    s = b / h;
    return true;
  }

  // rows (i, k) of Jt ← [c s; −s c] · rows (i, k)
  static void rotate_jt(Workspace& ws, int i, int k, Scalar c, Scalar s) {
    for (int m = 0; m < N; ++m) {
      const Scalar a = ws.Jt[i][m], b = ws.Jt[k][m];
      ws.Jt[i][m] = c * a + s * b;
      ws.Jt[k][m] = c * b - s * a;
    }
  }

  // Append constraint id with multiplier up; d = Jᵀn_id, z = J₂d₂ (compute_z) and d2 = ‖d₂‖² (the
  // dependence test's) must be current, as they are after a full step. One Householder reflection P = I − β v vᵀ on columns q … n−1
  // of J, with v = d₂ + sign(d_q)‖d₂‖e_q, maps d₂ to −sign(d_q)‖d₂‖e_q (R is untouched); the
  // column q of J is then negated if needed so that R keeps a positive diagonal. J₂v = z +
  // sign(d_q)‖d₂‖·(column q of J) reuses z, so the update is one rank-1 pass over J₂ — a third
  // of the work of the equivalent sweep of n − q − 1 Givens rotations.
  // Returns false if the new diagonal of R vanishes (should not happen after the dependence test).
  static bool add_constraint(Workspace& ws, int id, Scalar up, Scalar d2) {
    const int q = ws.active_count;
    if (q < 0 || q >= N) return false;  // cannot happen (q < N when z ≠ 0); keeps indices provable
    const Scalar sigma = std::sqrt(d2);
    if (!(sigma > Scalar(0))) return false;
    const Scalar dq = ws.d[q];
    const Scalar sign = dq < Scalar(0) ? Scalar(-1) : Scalar(1);
    const bool reflects = q + 1 < N;  // (the last column has nothing below d_q to zero)
    const Scalar beta = reflects ? Scalar(1) / (sigma * (sigma + abs(dq))) : Scalar(0);
    // Column q of J then maps n_p to −sign·σ (to d_q itself when it is the last column): make it +σ.
    const bool flip = reflects ? sign > Scalar(0) : dq < Scalar(0);
    if (lazy(ws) && ws.lazy_count == Workspace::kLazyReflectors) materialize(ws);
    if (lazy(ws)) {  // keep P and the flip as reflector lazy_count instead of applying them
      const int k = ws.lazy_count;
      ws.reflector_start[k] = q;
      ws.reflector_beta[k] = beta;
      ws.reflector[k][q] = reflects ? dq + sign * sigma : dq;
      for (int i = q + 1; i < N; ++i) ws.reflector[k][i] = ws.d[i];
      ws.reflector_flip[k] = flip ? 1 : 0;
      ws.lazy_count = k + 1;
    } else {
      if (reflects) {
        Scalar* w = ws.z;  // becomes J₂v
        for (int k = 0; k < N; ++k) w[k] += sign * sigma * ws.Jt[q][k];
        ws.d[q] = dq + sign * sigma;  // d₂ becomes v
        reflect_jt_rows(ws, q, beta, ws.d, w);
      }
      if (flip) negate_jt_row(ws, q);
    }
    ws.d[q] = sigma;
    for (int i = q + 1; i < N; ++i) ws.d[i] = Scalar(0);
    Scalar* column = r_column(ws, q);
    for (int i = 0; i <= q; ++i) column[i] = ws.d[i];
    ws.active[q] = id;
    ws.u[q] = up;
    ws.group_side[group_of(id)] = static_cast<signed char>(side_of(id) + 1);
    ws.active_count = q + 1;
    return true;
  }

  // Remove the active constraint at position l and retriangularise R. Columns l+1 … q−1 move one
  // place left, each with one entry below the diagonal (upper Hessenberg). Taken one column at a
  // time (R is stored by columns): apply the rotations already chosen for the columns before it,
  // then choose its own rotation in rows (j, j+1) to zero that entry, and apply it to J too.
  // The rotations are kept in ws.z / ws.work, free at this point of the iteration.
  static void drop_constraint(Workspace& ws, int l) {
    const int q = ws.active_count;
    if (q <= 0 || q > N || l < 0 || l >= q) return;  // cannot happen; keeps indices provable
    materialize(ws);  // the rotations act on J itself
    ws.group_side[group_of(ws.active[l])] = 0;
    for (int j = l; j < q - 1; ++j) {
      ws.active[j] = ws.active[j + 1];
      ws.u[j] = ws.u[j + 1];
    }
    Scalar* cosines = ws.z;
    Scalar* sines = ws.work;
    for (int j = l; j < q - 1; ++j) {
      Scalar* target = r_column(ws, j);             // rows 0 … j
      const Scalar* source = r_column(ws, j + 1);   // rows 0 … j+1, stored right after target
      const Scalar below = source[j + 1];
      for (int i = 0; i <= j; ++i) target[i] = source[i];
      for (int t = l; t < j; ++t) {
        const Scalar a = target[t], b = target[t + 1];
        target[t] = cosines[t] * a + sines[t] * b;
        target[t + 1] = cosines[t] * b - sines[t] * a;
      }
      Scalar c, s, h;
      if (givens(target[j], below, c, s, h)) {
        target[j] = h;
        rotate_jt(ws, j, j + 1, c, s);
      }
      cosines[j] = c;
      sines[j] = s;
    }
    ws.active_count = q - 1;
  }

  // --- steepest edge (see STEEPEST EDGE) -----------------------------------------------------

  static constexpr int kSteepestEdgeAfter = 8;  // active-set changes of a solve before the weights are kept

  // wₖ = ‖J₂ᵀnₖ‖² = Σ_{i ≥ q} (row i of Jt · nₖ)² for every group; J must be explicit.
  static void compute_edge_weights(const Qp& qp, Workspace& ws) {
    if constexpr (kSteepestEdge) {  // (edge_weight has one slot otherwise)
      const int q = ws.active_count;
      for (int r = 0; r < M; ++r) {
        const Row row = row_of(qp, r);
        multiply_rows(ws.Jt, q, N, row.begin, row.length, row.values, row.first, ws.work);
        Scalar w = Scalar(0);
        for (int i = q; i < N; ++i) w += ws.work[i] * ws.work[i];
        ws.edge_weight[r] = w;
      }
      for (int v = 0; v < N; ++v) ws.edge_weight[M + v] = Scalar(0);
      for (int i = q; i < N; ++i)
        for (int v = 0; v < N; ++v) ws.edge_weight[M + v] += ws.Jt[i][v] * ws.Jt[i][v];
      ws.edge_valid = true;
    } else {
      (void)qp;
      (void)ws;
    }
  }

  // J₂J₂ᵀ changes by factor·v vᵀ: wₖ += factor·(nₖᵀv)². An addition of p removes v = z = J₂d₂
  // (current) with factor −1/‖d₂‖²; a drop adds v = Jt[q], the column of J that joins J₂.
  // kMovesX: x just moved by step·v (an addition's full step), so the kept row values move by
  // step·aᵣᵀv, the products this update forms anyway.
  template <bool kMovesX = false>
  static void update_edge_weights(const Qp& qp, Workspace& ws, const Scalar* v, Scalar factor,
                                  Scalar step = Scalar(0)) {
    if constexpr (kSteepestEdge) {
      const bool move_values = kMovesX && ws.row_values != kRowValuesNone;
      for (int r = 0; r < M; ++r) {
        const Scalar a = row_dot(qp, r, v);
        ws.edge_weight[r] += factor * (a * a);
        if (move_values) ws.row_value()[r] += step * a;
      }
      if (move_values) ws.row_values = kRowValuesMoved;
      for (int i = 0; i < N; ++i) ws.edge_weight[M + i] += factor * (v[i] * v[i]);
    } else {
      (void)qp;
      (void)ws;
      (void)v;
      (void)factor;
      (void)step;
    }
  }

  // aᵣᵀx of every row into ws.row_value() (see STEEPEST EDGE, row values).
  static void compute_row_values(const Qp& qp, Workspace& ws) {
    if constexpr (kSteepestEdge) {
      for (int r = 0; r < M; ++r) ws.row_value()[r] = row_dot(qp, r, ws.x);
      ws.row_values = kRowValuesComputed;
    } else {
      (void)qp;
      (void)ws;
    }
  }

  // drop_constraint, with the weights kept current.
  static void drop(const Qp& qp, Workspace& ws, int l) {
    drop_constraint(ws, l);
    const int q = ws.active_count;  // the column that joined J₂
    if (kSteepestEdge && ws.edge_valid && q >= 0 && q < N) update_edge_weights(qp, ws, ws.Jt[q], Scalar(1));
  }

  // --- the GI iteration ------------------------------------------------------------------------

  // f_eff −= c·n_id (soft rows: c = ρ when id saturates or its reversal's multiplier reaches ρ).
  static void shift_linear_term(const Qp& qp, Workspace& ws, int id, Scalar c) {
    if constexpr (kSoftRows) {
      add_normal(qp, id, -c, ws.f_eff);
    } else {
      (void)qp;
      (void)ws;
      (void)id;
      (void)c;
    }
  }

  // Constraint id's multiplier reached its cap ρ: a side saturates, a reversal ends its side's
  // saturation. Returns true when the side has a quadratic weight: the Hessian of the subproblem
  // changes, and solve() restarts from the new saturation (see SOFT ROWS).
  static bool reach_cap(const Qp& qp, Workspace& ws, int id, Scalar cap) {
    if constexpr (kSoftRows) {
      const int group = group_of(id);
      ws.saturated[group] = static_cast<signed char>(is_reversed(id) ? 0 : side_of(id) + 1);
      if (quadratic_of(qp, group) > Scalar(0)) return true;
      shift_linear_term(qp, ws, id, cap);
    } else {
      (void)qp;
      (void)ws;
      (void)id;
      (void)cap;
    }
    return false;
  }

  // (J, R) for the subproblem of the current saturation and the current active set, keeping x and
  // u: factorise H_eff, then append the active normals in order (each one Householder step).
  static bool refactorize(const Qp& qp, Workspace& ws) {
    const Objective objective = subproblem(qp, ws);
    const int q = active_size(ws);
    if (!factorize(objective.H, ws, Scalar(0), q)) return false;
    ws.active_count = 0;
    for (int g = 0; g < M + N; ++g) ws.group_side[g] = 0;
    for (int a = 0; a < q; ++a) {
      const int id = ws.active[a];
      compute_d(qp, ws, id);
      Scalar d2 = Scalar(0);
      for (int i = a; i < N; ++i) d2 += ws.d[i] * ws.d[i];
      compute_z(ws);
      if (!add_constraint(ws, id, ws.u[a], d2)) return false;
    }
    return true;
  }

  // At the optimum of the subproblem: a saturated side with a quadratic weight back inside its
  // bound (v < 0, where its model ρv + qv² is no longer the penalty) leaves saturation, and the
  // method restarts on the new subproblem. (Entering its reversal instead would change the
  // gradient where the multiplier reaches ρ with v ≠ 0: the dual path would break.)
  static bool leave_quadratic_saturation(const Qp& qp, Workspace& ws, Scalar tol) {
    bool changed = false;
    if constexpr (kSoftRows) {
      for (int j = 0; j < M; ++j) {
        const int side = ws.saturated[j];
        if (side == 0 || !(quadratic_of(qp, j) > Scalar(0))) continue;
        const int id = kReversed + 2 * j + side - 1;
        const Scalar s = slack(qp, id, ws.x);
        if (s < Scalar(0) && violated_beyond_tolerance(qp, j, -s, rhs(qp, id), tol)) {
          ws.saturated[j] = 0;
          changed = true;
        }
      }
    } else {
      (void)qp;
      (void)ws;
      (void)tol;
    }
    return changed;
  }

  // The claim "infeasible" (p violated, its normal dependent on the active ones, no multiplier
  // that could be traded for it) is Farkas's certificate y_p = 1, y_j = −r_j ≥ 0: every feasible
  // x has Σ yₖ(nₖᵀx − bₖ) ≥ 0, i.e. eᵀx ≥ g with e = n_p − N r and g = b_p − Σ r_j b_j, so the
  // data are infeasible if e vanishes and g > 0. The dependence test ‖d₂‖ ≤ κ‖d‖ is taken in the
  // metric of J = L⁻ᵀQ, which a badly scaled H distorts, and p's violation at x may be the drift
  // of x rather than the data; so e and g are formed from the QP's own rows and bounds: e must be
  // rounding (√ε) relative to the normals it combines, and g positive beyond the rounding of its
  // own sum: the q + 1 products and sums of g carry an error of at most γ₍q₊₂₎ (|b_p| + Σ|r_j b_j|)
  // (Higham, Accuracy and Stability of Numerical Algorithms, 3.1), bounded here by (q + 2)·ε·(…).
  // Otherwise the solve ends as a numerical failure, not as a wrong "infeasible" (docs/stress.md:
  // these tests remove the wrong answers of 20 000 stressed QPs and keep every true one; a
  // tolerance on g, or a bound on eᵀx at the current x's scale, rejected 29 and 37 true ones).
  static Scalar normal_size(const Qp& qp, int id) {
    const int group = group_of(id);
    if (!is_row(group)) return Scalar(1);
    const Row row = row_of(qp, group);
    Scalar largest = Scalar(0);
    for (int t = 0; t < row.length; ++t) largest = max(largest, abs(row.values[t]));
    return largest;
  }
  static bool infeasibility_certified(const Qp& qp, Workspace& ws, int p) {
    Scalar* e = ws.x_trial;  // scratch: refinement has not started
    for (int k = 0; k < N; ++k) e[k] = Scalar(0);
    add_normal(qp, p, Scalar(1), e);
    Scalar size = normal_size(qp, p), gap = rhs(qp, p), gap_scale = abs(rhs(qp, p));
    for (int j = 0; j < ws.active_count; ++j) {
      const int id = ws.active[j];
      add_normal(qp, id, -ws.r[j], e);
      size += abs(ws.r[j]) * normal_size(qp, id);
      gap -= ws.r[j] * rhs(qp, id);
      gap_scale += abs(ws.r[j] * rhs(qp, id));
    }
    Scalar largest = Scalar(0), at_x = Scalar(0);
    for (int k = 0; k < N; ++k) {
      largest = max(largest, abs(e[k]));
      at_x += abs(e[k] * ws.x[k]);
    }
    return largest <= kSqrtEpsilon * size && gap > Scalar(ws.active_count + 2) * kEpsilon * gap_scale && gap > at_x;
  }

  // Step 1 within iterate(): on the kept row values once the steepest-edge weights are (see
  // STEEPEST EDGE, row values).
  // `scan_values`: choose()'s `values`.
  static int choose_in_iterate(const Qp& qp, const QpSettings& settings, Workspace& ws, Scalar tol, Scalar& margin,
                               Scalar* scan_values) {
    if constexpr (kSteepestEdge) {
      if (ws.edge_valid && ws.row_values == kRowValuesNone) compute_row_values(qp, ws);
      if (ws.row_values != kRowValuesNone) {
        int p = choose<true>(qp, settings, ws, tol, &margin, scan_values);
        if (p < 0 && ws.row_values == kRowValuesMoved) {  // stop on values computed from x only
          compute_row_values(qp, ws);
          p = choose<true>(qp, settings, ws, tol, &margin, scan_values);
        }
        return p;
      }
    }
    return choose(qp, settings, ws, tol, &margin, scan_values);
  }

  // `restart`: p, a side with a quadratic weight, saturated or left saturation while violated,
  // where the new quadratic term moves the gradient (solve() restarts on the new subproblem).
  // `margin`: the final scan's margin (see choose) when the result is optimal; `scan_values`
  // (M, solve() passes QpResult::y_rows, free until report()) the scans' row values.
  static QpStatus iterate(const Qp& qp, const QpSettings& settings, Workspace& ws, Scalar tol,
                          int& iterations, bool& restart, Scalar& margin, Scalar* scan_values) {
    restart = false;
    margin = Scalar(0);
    if constexpr (kSteepestEdge) ws.row_values = kRowValuesNone;  // x may have changed since the last call
    for (;;) {
      if (kSteepestEdge && !ws.edge_valid && iterations >= kSteepestEdgeAfter && !lazy(ws)) compute_edge_weights(qp, ws);
      const int p = choose_in_iterate(qp, settings, ws, tol, margin, scan_values);
      if (p < 0) {
        restart = leave_quadratic_saturation(qp, ws, tol);
        return QpStatus::kOptimal;
      }
      Scalar up = Scalar(0);  // multiplier of p
      Scalar sp = slack(qp, p, ws.x);
      Scalar p_cap = Scalar(0);
      bool p_capped = cap_of(qp, p, p_cap);
      // p a soft side with a quadratic weight whose multiplier passed ρ: it stays violated by
      // v = (u⁺ − ρ)/(2q), the full step ends there (sₚ + t·zᵀnₚ + t/(2q) = 0), and p saturates.
      Scalar p_regularisation = Scalar(0);
      for (;;) {
        if (iterations >= settings.max_iterations) return QpStatus::kMaxIterations;
        const int q = ws.active_count;
        compute_d(qp, ws, p);
        Scalar dd = Scalar(0), d2 = Scalar(0);
        for (int i = 0; i < N; ++i) dd += ws.d[i] * ws.d[i];
        for (int i = q; i < N; ++i) d2 += ws.d[i] * ws.d[i];
        if (!std::isfinite(dd)) return QpStatus::kNumericalFailure;
        if constexpr (kSteepestEdge) {
          if (ws.edge_valid) ws.edge_weight[group_of(p)] = d2;  // exact: the updates' rounding stops here
        }
        for (int i = 0; i < q; ++i) ws.r[i] = ws.d[i];
        solve_r(ws, ws.r, ws.r);

        // Full step length t₂.
        bool full_possible = false;
        Scalar t2 = Scalar(0), ztn = Scalar(0);
        const bool moves = q < N && d2 > kDependence * kDependence * dd;
        if (moves) {
          compute_z(ws);
          ztn = normal_dot(qp, p, ws.z);
          if (ztn > Scalar(0)) {
            full_possible = true;
            t2 = -sp / ztn;
            if (t2 < Scalar(0)) t2 = Scalar(0);
          }
        }
        if (kSoftRows && p_regularisation > Scalar(0)) {
          full_possible = true;
          t2 = (-sp - (up - p_cap) * p_regularisation) / ((moves ? ztn : Scalar(0)) + p_regularisation);
          if (t2 < Scalar(0)) t2 = Scalar(0);
        }
        // Partial (dual) step length t₁ and the blocking constraint.
        int l = -1;
        Scalar t1 = Scalar(0);
        for (int j = 0; j < q; ++j) {
          if (ws.r[j] > Scalar(0)) {
            const Scalar ratio = ws.u[j] / ws.r[j];
            if (l < 0 || ratio < t1) {
              t1 = ratio;
              l = j;
            }
          }
        }
        // Cap step length t₃ (soft rows): an active multiplier rising to its ρ (uⱼ − t rⱼ = ρ), or
        // p's own (u⁺ + t = ρ); c = q stands for p.
        int c = -1;
        Scalar t3 = Scalar(0), c_cap = Scalar(0);
        if constexpr (kSoftRows) {
          for (int j = 0; j < q; ++j) {
            Scalar cap;
            if (ws.r[j] < Scalar(0) && cap_of(qp, ws.active[j], cap)) {
              const Scalar ratio = (cap - ws.u[j]) / -ws.r[j];
              if (c < 0 || ratio < t3) {
                t3 = ratio;
                c = j;
                c_cap = cap;
              }
            }
          }
          if (p_capped && (c < 0 || p_cap - up < t3)) {
            t3 = p_cap - up;
            c = q;
            c_cap = p_cap;
          }
          if (t3 < Scalar(0)) t3 = Scalar(0);
        }
        if (!full_possible && l < 0 && c < 0)
          return infeasibility_certified(qp, ws, p) ? QpStatus::kInfeasible : QpStatus::kNumericalFailure;

        const bool take_full = full_possible && (l < 0 || t2 <= t1) && (c < 0 || t2 <= t3);
        const bool take_cap = !take_full && c >= 0 && (l < 0 || t3 < t1);
        const Scalar t = take_full ? t2 : (take_cap ? t3 : t1);
        if (!std::isfinite(t)) return QpStatus::kNumericalFailure;
        // A full step adds p, except on a regularised soft side, which reaches its cap instead.
        const bool adds_p = take_full && !(kSoftRows && p_regularisation > Scalar(0));

        if (moves && (ztn > Scalar(0) || p_regularisation > Scalar(0))) {
          for (int k = 0; k < N; ++k) ws.x[k] += t * ws.z[k];
          if constexpr (kSteepestEdge) {  // kept row values follow x only through an addition's weight update
            if (!adds_p || !ws.edge_valid) ws.row_values = kRowValuesNone;
          }
        }
        for (int j = 0; j < q; ++j) {
          ws.u[j] -= t * ws.r[j];
          if (ws.u[j] < Scalar(0)) ws.u[j] = Scalar(0);  // rounding only: t ≤ t₁
        }
        up += t;
        ++iterations;

        if (take_full && !adds_p) {
          // v = (u⁺ − ρ)/(2q): H_eff x + f_eff = N u holds for the saturated subproblem.
          reach_cap(qp, ws, p, p_cap);
          if (!refactorize(qp, ws)) return QpStatus::kNumericalFailure;
          break;
        }
        if (adds_p) {
          if (kSteepestEdge && ws.edge_valid) update_edge_weights<true>(qp, ws, ws.z, -(Scalar(1) / d2), t);
          if (!add_constraint(ws, p, up, d2)) return QpStatus::kNumericalFailure;
          break;  // back to step 1
        }
        if (take_cap) {
          if (c == q) {  // p saturates (or its reversal ends the saturation): it is not added
            if (!is_reversed(p) && quadratic_of(qp, group_of(p)) > Scalar(0)) {
              p_regularisation = Scalar(1) / (Scalar(2) * quadratic_of(qp, group_of(p)));
              p_capped = false;
              sp = slack(qp, p, ws.x);
              continue;
            }
            restart = reach_cap(qp, ws, p, c_cap);
            if (restart) return QpStatus::kOptimal;
            break;
          }
          const int id = ws.active[c];
          drop(qp, ws, c);
          // An active side is met with equality: the quadratic term changes H but not the
          // gradient at x, so x and u stay a point of the dual path; only (J, R) is rebuilt.
          if (reach_cap(qp, ws, id, c_cap) && !refactorize(qp, ws)) return QpStatus::kNumericalFailure;
          sp = slack(qp, p, ws.x);
          continue;
        }
        ws.u[l] = Scalar(0);
        drop(qp, ws, l);
        sp = slack(qp, p, ws.x);
      }
    }
  }

  // --- refinement and reporting ---------------------------------------------------------------

  // ρ_d = Hx + f − N u into `rd`; ρ_p (active) into `rp`; returns max(‖ρ_d‖∞, ‖ρ_p‖∞). With `hx`,
  // Hx is kept there as well (the same products: report() can take them, see solve()).
  static Scalar active_residual(const Qp& qp, const Objective& objective, const Workspace& ws, const Scalar* x,
                                const Scalar* u, Scalar* rd, Scalar* rp, Scalar* hx = nullptr) {
    Scalar* product = hx ? hx : rd;
    multiply_h<false>(objective.H, x, product);
    for (int i = 0; i < N; ++i) rd[i] = product[i] + objective.f[i];
    for (int a = 0; a < ws.active_count; ++a) add_normal(qp, ws.active[a], -u[a], rd);  // −u·nₖ
    Scalar worst = Scalar(0);
    for (int i = 0; i < N; ++i) worst = max(worst, abs(rd[i]));
    for (int a = 0; a < ws.active_count; ++a) {
      rp[a] = slack(qp, ws.active[a], x);
      worst = max(worst, abs(rp[a]));
    }
    return worst;
  }

  // The size of the terms that cancel in ρ_d at x, max_i (|f_i| + Σ_k |H_ik x_k|): a residual
  // below a few ε times it is rounding, not an error to refine away. `sizes`: N scratch values.
  static Scalar cancelling_magnitude(const Objective& objective, const Scalar* x, Scalar* sizes) {
    multiply_h<true>(objective.H, x, sizes);
    Scalar largest = Scalar(0);
    for (int i = 0; i < N; ++i) largest = max(largest, abs(objective.f[i]) + sizes[i]);
    return largest;
  }
  // A lower bound of it in O(n), max_i (|f_i| + |H_ii x_i|): its own terms of the same sums.
  static Scalar cancelling_magnitude_floor(const Objective& objective, const Scalar* x) {
    Scalar largest = Scalar(0);
    for (int i = 0; i < N; ++i) largest = max(largest, abs(objective.f[i]) + abs(objective.H[Qp::upper_index(i, i)] * x[i]));
    return largest;
  }
  // The residual that is rounding of terms of that size: refine() applies it to the floor first,
  // then to the magnitude, so both tests must be this one.
  static Scalar rounding_level(Scalar magnitude) { return Scalar(16) * kEpsilon * (Scalar(1) + magnitude); }

  // Returns how far x moved (the sum of the kept steps' ‖δx‖₂, a bound on the whole move).
  // `hx_kept`: whether ws.x_trial holds qp.H·x of the returned x (no pass ran, so x did not move,
  // and the subproblem's H is the QP's own: a saturated soft row with a quadratic weight changes it).
  static Scalar refine(const Qp& qp, const Objective& objective, Workspace& ws, bool& hx_kept) {
    const int q = ws.active_count;
    Scalar* rd = ws.work;
    Scalar* rp = ws.r;
    Scalar current = active_residual(qp, objective, ws, ws.x, ws.u, rd, rp, ws.x_trial);
    // A residual within rounding of the floor is within rounding of the magnitude itself: no pass
    // would run, and the n² product for the magnitude is left out (the same decisions either way;
    // on the thesis corner nearly every solve ends here).
    const bool within_rounding = !(current > rounding_level(cancelling_magnitude_floor(objective, ws.x)));
    hx_kept = within_rounding && objective.H == qp.H;
    if (within_rounding) return Scalar(0);
    const Scalar rounding = rounding_level(cancelling_magnitude(objective, ws.x, ws.x_trial));
    Scalar moved = Scalar(0);
    for (int pass = 0; pass < 2 && current > rounding; ++pass) {
      // w₁ = R⁻ᵀ(−ρ_p) into d[0..q); w₂ = −J₂ᵀρ_d into d[q..n)
      for (int a = 0; a < q; ++a) ws.d[a] = -rp[a];
      solve_rt(ws, ws.d, ws.d);
      if (lazy(ws)) {
        for (int k = 0; k < N; ++k) ws.z[k] = rd[k];
        solve_lower(ws, ws.z, 0);
        apply_qt(ws, ws.z);  // z = Jᵀρ_d
        for (int i = q; i < N; ++i) ws.d[i] = -ws.z[i];
        for (int k = 0; k < N; ++k) ws.x_trial[k] = ws.d[k];
        apply_q(ws, ws.x_trial);
        solve_upper(ws, ws.x_trial);  // J w
        for (int k = 0; k < N; ++k) ws.x_trial[k] += ws.x[k];
      } else {
        multiply_rows(ws.Jt, q, N, 0, N, rd, rd[0], ws.d);
        for (int i = q; i < N; ++i) ws.d[i] = -ws.d[i];
        // δx = J w
        for (int k = 0; k < N; ++k) ws.x_trial[k] = ws.x[k];
        for (int i = 0; i < N; ++i) {
          const Scalar wi = ws.d[i];
          for (int k = 0; k < N; ++k) ws.x_trial[k] += wi * ws.Jt[i][k];
        }
        // J₁ᵀρ_d
        multiply_rows(ws.Jt, 0, q, 0, N, rd, rd[0], ws.z);
      }
      // δu = R⁻¹(w₁ + J₁ᵀρ_d)
      for (int a = 0; a < q; ++a) ws.z[a] += ws.d[a];
      solve_r(ws, ws.z, ws.z);
      bool signs_ok = true;
      for (int a = 0; a < q; ++a) {
        ws.u_trial[a] = ws.u[a] + ws.z[a];
        if (!(ws.u_trial[a] >= Scalar(0))) signs_ok = false;
        Scalar cap;
        if (kSoftRows && cap_of(qp, ws.active[a], cap) && !(ws.u_trial[a] <= cap)) signs_ok = false;
      }
      if (!signs_ok) break;
      const Scalar trial = active_residual(qp, objective, ws, ws.x_trial, ws.u_trial, rd, rp);
      if (!(trial < current)) break;
      current = trial;
      Scalar step = Scalar(0);
      for (int k = 0; k < N; ++k) {
        step += (ws.x_trial[k] - ws.x[k]) * (ws.x_trial[k] - ws.x[k]);
        ws.x[k] = ws.x_trial[k];
      }
      for (int a = 0; a < q; ++a) ws.u[a] = ws.u_trial[a];
      moved += std::sqrt(step);
    }
    return moved;
  }

  // x ← x with every active bound met exactly. x ← x + t z leaves an active bound off by the
  // rounding of the steps, within the tolerance but not zero; a large gradient on that variable
  // turns the gap into an objective error (f = 6.6e12 on a bound 3.7e-10 away in the stress run).
  // A bound further off than the tolerance is left alone: the KKT check is to see that point.
  // Returns whether some x_i changed.
  static bool snap_active_bounds(const Qp& qp, Workspace& ws, Scalar tol) {
    bool moved = false;
    for (int a = 0; a < active_size(ws); ++a) {
      const int id = ws.active[a];
      const int group = group_of(id);
      if (is_row(group) || is_reversed(id)) continue;
      const Scalar bound = side_of(id) == 1 ? qp.ub[group - M] : qp.lb[group - M];
      Scalar& xi = ws.x[group - M];
      if (abs(xi - bound) <= tol * (Scalar(1) + abs(bound)) && (xi < bound || xi > bound)) {
        xi = bound;
        moved = true;
      }
    }
    return moved;
  }

  static Scalar violation(Scalar v, Scalar lo, Scalar hi) {
    Scalar worst = Scalar(0);
    if (finite_bound(lo)) worst = max(worst, lo - v);
    if (finite_bound(hi)) worst = max(worst, v - hi);
    return worst;
  }

  static Scalar finite_or_infinity(Scalar v) { return std::isfinite(v) ? v : kQpInfinity; }

  // x ← a finite fallback point: 0 clipped to the finite bounds.
  static void fallback_point(const Qp& qp, Workspace& ws) {
    for (int i = 0; i < N; ++i) {
      Scalar v = Scalar(0);
      if (finite_bound(qp.lb[i]) && v < qp.lb[i]) v = qp.lb[i];
      if (finite_bound(qp.ub[i]) && v > qp.ub[i]) v = qp.ub[i];
      ws.x[i] = std::isfinite(v) ? v : Scalar(0);
    }
  }

  static void report(const Qp& qp, const Workspace& ws, int iterations, bool with_multipliers,
                     Result& result) {
    Scalar grad[N];
    report(qp, ws, iterations, with_multipliers, result, grad);
  }

  // `grad` receives Hx + f + y_bounds + Aᵀy_rows at the reported point (kkt_met reads it). `hx`:
  // H·x of that point if the caller has it, computed by the same product (so the same values);
  // `rows_scanned`: result.y_rows holds aᵣᵀx of that point for every scanned_row() r, likewise.
  // Those rows carry no multiplier (they are inactive and not saturated), so their slots keep
  // the values until the row pass has read them.
  static void report(const Qp& qp, const Workspace& ws, int iterations, bool with_multipliers,
                     Result& result, Scalar (&grad)[N], const Scalar* hx = nullptr, bool rows_scanned = false) {
    for (int i = 0; i < N; ++i) {
      result.x[i] = ws.x[i];
      result.y_bounds[i] = Scalar(0);
    }
    for (int j = 0; j < Result::kRowSlots; ++j)
      if (j >= M || !(rows_scanned && scanned_row(qp, ws, j))) result.y_rows[j] = Scalar(0);
    if (with_multipliers) {
      for (int a = 0; a < ws.active_count; ++a) {
        const int id = ws.active[a];
        const int group = group_of(id);
        const Scalar y = negated(id) ? ws.u[a] : -ws.u[a];
        if (is_row(group)) result.y_rows[group] += y;
        else result.y_bounds[group - M] += y;
      }
      // A saturated side carries ρ + 2q·v (v its violation) on its own normal.
      for (int j = 0; j < (kSoftRows ? M : 0); ++j) {
        const int side = saturated_side(ws, j);
        if (side == 0) continue;
        const int id = 2 * j + side - 1;
        const Scalar v = max(Scalar(0), -slack(qp, id, result.x));
        const Scalar lambda = penalty_of(qp, j) + Scalar(2) * quadratic_of(qp, j) * v;
        result.y_rows[j] += negated(id) ? lambda : -lambda;
      }
    }
    result.iterations = iterations;
    result.active_count = with_multipliers ? ws.active_count : 0;

    // objective, stationarity and feasibility at the reported point
    Scalar objective = Scalar(0), dual = Scalar(0), primal = Scalar(0);
    if (hx) {
      for (int i = 0; i < N; ++i) grad[i] = hx[i];
    } else {
      multiply_h<false>(qp.H, result.x, grad);
    }
    for (int i = 0; i < N; ++i) {
      objective += result.x[i] * (Scalar(0.5) * grad[i] + qp.f[i]);
      grad[i] += qp.f[i] + result.y_bounds[i];
      primal = max(primal, violation(result.x[i], qp.lb[i], qp.ub[i]));
    }
    for (int j = 0; j < M; ++j) {
      const bool from_scan = rows_scanned && scanned_row(qp, ws, j);
      const Scalar value = from_scan ? result.y_rows[j] : row_dot(qp, j, result.x);
      if (from_scan) result.y_rows[j] = Scalar(0);
      const Scalar y = result.y_rows[j];
      if (abs(y) > Scalar(0)) {  // only active rows carry a multiplier
        const Row row = row_of(qp, j);
        if (row.length > 0) grad[row.begin] += row.first * y;
        for (int t = 1; t < row.length; ++t) grad[row.begin + t] += row.values[t] * y;
      }
      const Scalar row_violation = violation(value, qp.lbA[j], qp.ubA[j]);
      if (kSoftRows && is_soft(qp, j)) {  // a soft row's violation is paid for, not an error
        objective += penalty_of(qp, j) * row_violation + quadratic_of(qp, j) * row_violation * row_violation;
      } else {
        primal = max(primal, row_violation);
      }
    }
    for (int i = 0; i < N; ++i) dual = max(dual, abs(grad[i]));
    result.objective = finite_or_infinity(objective);
    result.primal_residual = finite_or_infinity(primal);
    result.dual_residual = finite_or_infinity(dual);
  }

  // The final KKT check, on the reported point and multipliers (report() computed the residuals):
  // `optimal` only if every violation is within tol·(1 + largest finite |bound|) and
  //     ‖Hx + f + Aᵀy_rows + y_bounds‖∞ ≤ max(tol, √ε) · maxᵢ Hᵢᵢ · (1 + ‖x‖∞).
  // Divided by ‖H‖ (≤ maxᵢ Hᵢᵢ for H ≻ 0) the residual bounds the error of x, so the test does not
  // depend on how H, f and the rows are scaled; a gradient whose rounding alone exceeds it (an
  // entry of 1e18 cancelled by multipliers of 1e18 against H ~ 1e4) is not certified.
  // `sides_hold`: solve() has just scanned every side at this x (after the last refinement) and
  // found none violated; the scan is not repeated.
  static bool kkt_met(const Qp& qp, const QpSettings& settings, const Workspace& ws, const Result& result,
                      const Scalar (&grad)[N], Scalar tol, bool sides_hold) {
    // Every side within its own tolerance, the stopping test of choose() (a bound on the largest
    // |bound| alone would let a row scaled by 1e-8 be violated by all it is worth).
    QpSettings scan = settings;
    scan.warm_start = false;
    if (!sides_hold && choose(qp, scan, ws, tol) >= 0) return false;
    // choose() skips the active sides; they must hold with equality (complementarity: a side
    // that carries a multiplier of 1e10 a little inside its bound is as wrong as a violated one).
    for (int a = 0; a < ws.active_count; ++a) {
      const int id = ws.active[a];
      if (violated_beyond_tolerance(qp, group_of(id), abs(slack(qp, id, result.x)), rhs(qp, id), tol)) return false;
    }
    Scalar h_max = Scalar(0), x_max = Scalar(0), bound_max = Scalar(0);
    for (int i = 0; i < N; ++i) {
      h_max = max(h_max, qp.h(i, i));
      x_max = max(x_max, abs(result.x[i]));
      if (finite_bound(qp.lb[i])) bound_max = max(bound_max, abs(qp.lb[i]));
      if (finite_bound(qp.ub[i])) bound_max = max(bound_max, abs(qp.ub[i]));
    }
    for (int j = 0; j < M; ++j) {
      if (finite_bound(qp.lbA[j])) bound_max = max(bound_max, abs(qp.lbA[j]));
      if (finite_bound(qp.ubA[j])) bound_max = max(bound_max, abs(qp.ubA[j]));
    }
    const Scalar dual_tolerance = max(tol, kSqrtEpsilon) * h_max * (Scalar(1) + x_max);
    if (!(result.primal_residual <= tolerance_at(tol, bound_max) && result.dual_residual <= dual_tolerance)) return false;
    return jacobi_stationarity_met(qp, result, grad, tol);
  }

  // The same stationarity test per variable in the variables z = diag(√Hᵢᵢ) x, where H has a unit
  // diagonal: |ρᵢ| / √Hᵢᵢ ≤ max(tol, √ε) · (maxₖ √Hₖₖ|xₖ| + maxₖ |fₖ| / √Hₖₖ). Unchanged by a
  // diagonal rescaling of the variables, which the test above is not: with variables scaled by
  // 1e±3 its maxᵢ Hᵢᵢ hides the residual of every variable but the largest.
  // `grad`: the gradient of the Lagrangian at the reported point, from report().
  static bool jacobi_stationarity_met(const Qp& qp, const Result& result, const Scalar (&grad)[N], Scalar tol) {
    Scalar root[N];
    Scalar size = Scalar(0);
    for (int i = 0; i < N; ++i) {
      root[i] = std::sqrt(qp.h(i, i));
      size = max(size, max(root[i] * abs(result.x[i]), abs(qp.f[i]) / root[i]));
    }
    const Scalar limit = max(tol, kSqrtEpsilon) * size;
    for (int i = 0; i < N; ++i)
      if (!(abs(grad[i]) <= limit * root[i])) return false;
    return true;
  }

  static bool x_is_finite(const Workspace& ws) {
    for (int i = 0; i < N; ++i)
      if (!std::isfinite(ws.x[i])) return false;
    return true;
  }

  static void remember_active_set(Workspace& ws) {
    for (int a = 0; a < ws.active_count; ++a) ws.previous_active[a] = ws.active[a];
    ws.previous_count = ws.active_count;
  }

  static void clear_saturation(Workspace& ws) {
    if constexpr (kSoftRows)
      for (int j = 0; j < Workspace::kSoftSlots; ++j) ws.saturated[j] = 0;
    (void)ws;
  }

  // The subproblem of the current saturation (see SOFT ROWS): f_eff = f − Σ (ρ + 2q·b) n over the
  // saturated sides, and H_eff = H + Σ 2q·n nᵀ once a saturated side has a quadratic weight.
  static Objective subproblem(const Qp& qp, Workspace& ws) {
    if constexpr (kSoftRows) {
      for (int i = 0; i < N; ++i) ws.f_eff[i] = qp.f[i];
      bool quadratic = false;
      for (int j = 0; j < M; ++j) {
        if (!is_soft(qp, j) || ws.saturated[j] < 0 || ws.saturated[j] > 2) ws.saturated[j] = 0;
        const int side = ws.saturated[j];
        if (side == 0) continue;
        const int id = 2 * j + side - 1;
        if (!side_exists(qp, id)) {
          ws.saturated[j] = 0;
          continue;
        }
        const Scalar q2 = Scalar(2) * quadratic_of(qp, j);
        shift_linear_term(qp, ws, id, penalty_of(qp, j) + q2 * rhs(qp, id));
        quadratic = quadratic || q2 > Scalar(0);
      }
      if (!quadratic) return {qp.H, ws.f_eff};
      for (int t = 0; t < Qp::kTriangle; ++t) ws.H_eff[t] = qp.H[t];
      for (int j = 0; j < M; ++j) {
        const Scalar q2 = Scalar(2) * quadratic_of(qp, j);
        if (ws.saturated[j] == 0 || !(q2 > Scalar(0))) continue;
        const Row row = row_of(qp, j);
        const auto value = [&row](int t) { return t == 0 ? row.first : row.values[t]; };
        for (int a = 0; a < row.length; ++a) {
          Scalar* h = upper_row(ws.H_eff, row.begin + a);
          const Scalar va = q2 * value(a);
          for (int b = a; b < row.length; ++b) h[row.begin + b] += va * value(b);
        }
      }
      return {ws.H_eff, ws.f_eff};
    } else {
      (void)ws;
      return {qp.H, qp.f};
    }
  }

  // The subproblem subproblem() built last, as changed since (f_eff in place).
  static Objective current_objective(const Qp& qp, const Workspace& ws) {
    if constexpr (kSoftRows) {
      for (int j = 0; j < M; ++j)
        if (ws.saturated[j] != 0 && quadratic_of(qp, j) > Scalar(0)) return {ws.H_eff, ws.f_eff};
      return {qp.H, ws.f_eff};
    } else {
      (void)ws;
      return {qp.H, qp.f};
    }
  }

  static QpStatus solve(const Qp& qp, const QpSettings& settings, Workspace& ws, Result& result) {
    const Scalar tol = settings.tolerance > Scalar(0) ? settings.tolerance : kDefaultTolerance;
    int iterations = 0;
    if (ws.previous_count < 0 || ws.previous_count > N) ws.previous_count = 0;
    if (!settings.warm_start) clear_saturation(ws);

    if (!data_is_valid(qp)) {
      clear_saturation(ws);
      fallback_point(qp, ws);
      report(qp, ws, 0, false, result);
      return QpStatus::kNumericalFailure;
    }
    // Once per saturation of the soft rows: without soft rows, or when no side with a quadratic
    // weight saturates or leaves saturation, exactly once.
    QpStatus status = QpStatus::kOptimal;
    bool sides_hold = false;  // the last scan, at the final x, found every side within its tolerance
    bool hx_kept = false;     // ws.x_trial holds H·x of the final x (the last refine() did not move it)
    bool scan_kept = false;   // result.y_rows holds the last scan's row values, taken at the final x
    Scalar* const scan_values = result.y_rows;  // (scratch until report())
    // A restart (SOFT ROWS, quadratic weight) starts from the active set reached so far, in a
    // cold solve too: from an empty set it would take the same path to the same restart.
    QpSettings run = settings;
    for (bool restart = true; restart;) {
      sides_hold = hx_kept = scan_kept = false;
      ws.active_count = 0;
      for (int g = 0; g < M + N; ++g) ws.group_side[g] = 0;
      const Objective objective = subproblem(qp, ws);
      // A warm start with more sides than reflections would form J within its first steps.
      const int expected_additions = run.warm_start ? ws.previous_count : 0;
      if (!factorize(objective.H, ws, settings.pivot_floor, expected_additions)) {
        clear_saturation(ws);
        fallback_point(qp, ws);
        report(qp, ws, 0, false, result);
        return QpStatus::kNumericalFailure;
      }
      unconstrained_minimizer(objective.f, ws);
      if (!bounds_are_consistent(qp)) {
        clear_saturation(ws);
        fallback_point(qp, ws);
        report(qp, ws, 0, false, result);
        return QpStatus::kInfeasible;
      }
      Scalar margin = Scalar(0);
      status = iterate(qp, run, ws, tol, iterations, restart, margin, scan_values);
      scan_kept = status == QpStatus::kOptimal;  // iterate() stops right after a scan that found nothing
      // Refinement reduces the active set's residual, which mixes the scales of all rows and of
      // stationarity: it may push an inactive side past its tolerance. Such a side is then added
      // as by any GI step (x, u and the factors stay consistent), at most twice. A move shorter
      // than the last scan's margin cannot have done that (half of it: rounding in the scan).
      for (int round = 0; status == QpStatus::kOptimal && !restart; ++round) {
        const Scalar moved = refine(qp, current_objective(qp, ws), ws, hx_kept);
        if (!hx_kept) scan_kept = false;  // (x may have moved; a refinement on H_eff keeps neither)
        if (round == 2) break;
        if (Scalar(2) * moved < margin) {
          sides_hold = true;
          break;
        }
        if (choose(qp, run, ws, tol, nullptr, scan_values) < 0) {
          sides_hold = scan_kept = true;
          break;
        }
        hx_kept = false;
        status = iterate(qp, run, ws, tol, iterations, restart, margin, scan_values);
        scan_kept = status == QpStatus::kOptimal;
      }
      if (restart) {
        ++iterations;  // a restart counts as a step, so max_iterations bounds the restarts too
        remember_active_set(ws);
        run.warm_start = true;
      }
    }
    if (!x_is_finite(ws)) {
      clear_saturation(ws);
      fallback_point(qp, ws);
      report(qp, ws, iterations, false, result);
      return QpStatus::kNumericalFailure;
    }
    if (status == QpStatus::kOptimal && snap_active_bounds(qp, ws, tol)) hx_kept = scan_kept = false;
    Scalar grad[N];  // the Lagrangian's gradient at the reported point (report, then kkt_met)
    // (H·x from the last refinement and the row values of the last scan when x has not moved
    // since: one n² product and one pass over A less per solve)
    const bool optimal = status == QpStatus::kOptimal;
    report(qp, ws, iterations, status != QpStatus::kNumericalFailure, result, grad,
           optimal && hx_kept ? ws.x_trial : nullptr, optimal && scan_kept);
    if (status == QpStatus::kOptimal && !kkt_met(qp, settings, ws, result, grad, tol, sides_hold)) status = QpStatus::kNumericalFailure;
    if (status == QpStatus::kOptimal || status == QpStatus::kMaxIterations) remember_active_set(ws);
    else clear_saturation(ws);
    return status;
  }

  // The warm start moved one stage on (see qp_shift_warm_start): each remembered id, and each
  // saturated soft side, to the same side of group shifted_group[g]; those mapped to −1 are dropped.
  static void shift_warm_start(Workspace& ws, const int* shifted_group) {
    if (ws.previous_count <= 0 || ws.previous_count > N) return;
    int kept = 0;
    for (int a = 0; a < ws.previous_count; ++a) {
      const int id = ws.previous_active[a];
      if (id < 0 || id >= (kSoftRows ? 2 : 1) * kReversed) continue;
      const int group = shifted_group[group_of(id)];
      if (group < 0) continue;
      ws.previous_active[kept++] = (is_reversed(id) ? kReversed : 0) + 2 * group + side_of(id);
    }
    ws.previous_count = kept;
    if constexpr (kSoftRows) {
      // Through a copy, since a row's saturation moves onto a row whose own is still to move; a
      // row that no row moves to starts unsaturated.
      int moved[Workspace::kSoftSlots];
      for (int g = 0; g < M; ++g) moved[g] = 0;
      for (int g = 0; g < M; ++g) {
        const int to = shifted_group[g];
        if (to >= 0 && to < M) moved[to] = ws.saturated[g];
      }
      for (int g = 0; g < M; ++g) ws.saturated[g] = static_cast<signed char>(moved[g]);
    }
  }
};

// Forget the warm-start active set (and clear the workspace).
template <int N, int M, bool S, bool E>
void qp_reset(QpWorkspace<N, M, S, E>& ws) {
  ws.active_count = 0;
  ws.previous_count = 0;
  ws.lazy_count = -1;
  ws.edge_valid = false;
  ws.row_values = kRowValuesNone;
  for (int g = 0; g < M + N; ++g) ws.group_side[g] = 0;
  for (int g = 0; g < QpWorkspace<N, M, S, E>::kSoftSlots; ++g) ws.saturated[g] = 0;
}

// Warm start for the next sampling period's QP, whose stage i is this one's stage i + 1: a side
// active (or a soft side saturated) on group g now is likely active on shifted_group[g] then (the
// same row or input one stage earlier; −1 where there is none). Only the order in which violated
// constraints enter changes, so the result is the same; call it once between two periods.
template <int N, int M, int K, bool S, bool E>
void qp_shift_warm_start(const DenseQp<N, M, K, S>&, QpWorkspace<N, M, S, E>& ws, const int (&shifted_group)[M + N]) {
  QpDualActiveSet<N, M, K, S, E>::shift_warm_start(ws, shifted_group);
}

// Whether H's Cholesky factorisation succeeds with every pivot above `pivot_floor` (the test of
// QpSettings::pivot_floor, on H alone). It uses the factor storage of `ws`, which every qp_solve
// rebuilds; the warm start is kept.
template <int N, int M, int K, bool S, bool E>
bool qp_factorizes(const DenseQp<N, M, K, S>& qp, Scalar pivot_floor, QpWorkspace<N, M, S, E>& ws) {
  return QpDualActiveSet<N, M, K, S, E>::factorize(qp.H, ws, pivot_floor);
}

// Solve the QP. `ws` must have been qp_reset() once before its first use.
template <int N, int M, int K, bool S, bool E>
QpStatus qp_solve(const DenseQp<N, M, K, S>& qp, const QpSettings& settings, QpWorkspace<N, M, S, E>& ws,
                  QpResult<N, M>& result) {
  return QpDualActiveSet<N, M, K, S, E>::solve(qp, settings, ws, result);
}
