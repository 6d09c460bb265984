#include "emit/kernel_emitter.h"

#include "emit/number_format.h"
#include "emit/storage.h"
#include "symbolic/cse_printer.h"

namespace mpcgen {
namespace {

std::string idx(const std::string& array, int i) { return array + "[" + std::to_string(i) + "]"; }

class KernelWriter {
 public:
  explicit KernelWriter(const ProblemIR& ir) : ir_(ir), precision_(ir.description.solver.precision) {}

  std::vector<Kernel> all() {
    std::vector<Kernel> kernels;
    if (ir_.is_linear()) {
      kernels.push_back(linear_stage());
    } else {
      kernels.push_back(model());
      kernels.push_back(nonlinear_stage());
    }
    kernels.push_back(product("apply_A", "y = A x over the structural nonzeros of A", ir_.A, false, "a"));
    kernels.push_back(product("apply_At", "y = A' x", ir_.A, true, "a"));
    kernels.push_back(product("apply_B", "y = B x over the structural nonzeros of B", ir_.B, false, "b"));
    kernels.push_back(product("apply_Bt", "y = B' x", ir_.B, true, "b"));
    // A run-time weight's kernel takes the weight (emit/runtime_data.cpp).
    const Description& d = ir_.description;
    if (d.Q.runtime == RuntimeKind::kLiteral) kernels.push_back(weight("apply_Q", "y = Q x (stage state weight)", d.Q));
    if (d.P.runtime == RuntimeKind::kLiteral) kernels.push_back(weight("apply_P", "y = P x (terminal state weight)", d.P));
    if (d.R.runtime == RuntimeKind::kLiteral) kernels.push_back(weight("apply_R", "y = R x (input weight)", d.R));
    if (d.S.size > 0 && d.S.runtime == RuntimeKind::kLiteral) kernels.push_back(weight("apply_S", "y = S x (input-change weight)", d.S));
    kernels.push_back(dot("dot_states", ir_.nx));
    kernels.push_back(dot("dot_inputs", ir_.nu));
    if (stage_major_columns(ir_)) {
      kernels.push_back(columns_product());
      kernels.push_back(columns_dot());
    }
    kernels.push_back(expand());
    return kernels;
  }

 private:
  const ProblemIR& ir_;
  Precision precision_;

  std::string literal(double v) const { return cpp_literal(v, precision_); }

  // `step` is what the discretisation step Ts reads as: the sampling period, or a stage's duration.
  symbolic::SymbolAccess access(const std::string& z, const std::string& u, const std::string& p,
                                const std::string& step = "kSamplingTime") const {
    symbolic::SymbolAccess names;
    for (int i = 0; i < ir_.nx; ++i) names[ir_.state_symbols[static_cast<std::size_t>(i)]] = idx(z, i);
    for (int i = 0; i < ir_.nu; ++i) names[ir_.input_symbols[static_cast<std::size_t>(i)]] = idx(u, i);
    for (int i = 0; i < ir_.np; ++i) names[ir_.parameter_symbols[static_cast<std::size_t>(i)]] = idx(p, i);
    for (const auto& c : ir_.constant_symbols) names[c] = "constant::" + c.get_name();
    names[ir_.sampling_time_symbol] = step;
    return names;
  }

  std::vector<std::string> print(const std::vector<symbolic::Assignment>& assignments,
                                 const symbolic::SymbolAccess& names) const {
    symbolic::CseOptions options;
    options.scalar_type = "Scalar";
    options.literal_suffix = precision_ == Precision::kFloat ? "f" : "";
    return symbolic::print_with_cse(assignments, names, options).lines;
  }

  Kernel model() const {
    Kernel k{"g(z, u, p): the discretised model",
             "void evaluate_model(const Scalar* z, const Scalar* u, const Scalar* p, Scalar* z_next)", {}};
    std::vector<symbolic::Assignment> out;
    for (int s = 0; s < ir_.nx; ++s) out.push_back({idx("z_next", s), ir_.discrete_rhs[static_cast<std::size_t>(s)]});
    k.lines = {"(void)z; (void)u; (void)p;"};
    for (auto& line : print(out, access("z", "u", "p"))) k.lines.push_back(line);
    return k;
  }

  // At the reference, or (solver.linearization: shifted, sqp_iterations > 1) at a point the
  // caller passes: linearize() chooses it.
  Kernel nonlinear_stage() const {
    const bool at_point = ir_.description.solver.linearizes_at_point();
    Kernel k{at_point ? "g and its non-structural Jacobian entries at (z, u, p_i) for stage i, sharing subexpressions"
                      : "g and its non-structural Jacobian entries at (zref_i, uref_i, p_i), sharing subexpressions",
             at_point ? "void evaluate_stage(const Scalar* z, const Scalar* u, const Scalar* p, int i, Scalar* g, Scalar* a, Scalar* b)"
                      : "void evaluate_stage(const Input& in, int i, Scalar* g, Scalar* a, Scalar* b)",
             {}};
    std::vector<symbolic::Assignment> out;
    for (int s = 0; s < ir_.nx; ++s) out.push_back({idx("g", s), ir_.discrete_rhs[static_cast<std::size_t>(s)]});
    for (const auto& e : ir_.A.entries) {
      if (e.kind == EntryKind::kVariable) out.push_back({idx("a", e.value_index), e.expression});
    }
    for (const auto& e : ir_.B.entries) {
      if (e.kind == EntryKind::kVariable) out.push_back({idx("b", e.value_index), e.expression});
    }
    if (at_point) {
      k.lines = {"(void)z; (void)u; (void)p; (void)i; (void)a; (void)b;"};
    } else {
      k.lines = {"const Scalar* z = in.zref[i];", "const Scalar* u = in.uref[i];", "const Scalar* p = in.param[i];",
                 "(void)z; (void)u; (void)p; (void)a; (void)b;"};
    }
    for (auto& line : print(out, access("z", "u", "p", ir_.uniform_stages ? "kSamplingTime" : "kStageDuration[i]")))
      k.lines.push_back(line);
    return k;
  }

  Kernel linear_stage() const {
    Kernel k{"copies the caller's A_i, B_i and evaluates g = A_i zref_i + B_i uref_i + c_i",
             "void evaluate_stage(const Input& in, int i, Scalar* g, Scalar* a, Scalar* b)", {}};
    for (int r = 0; r < ir_.nx; ++r) {
      std::string sum = "in.c[i][" + std::to_string(r) + "]";
      for (int c = 0; c < ir_.nx; ++c) {
        const std::string entry = "in.A[i][" + std::to_string(r) + "][" + std::to_string(c) + "]";
        k.lines.push_back(idx("a", ir_.A.at(r, c).value_index) + " = " + entry + ";");
        sum += " + " + entry + " * in.zref[i][" + std::to_string(c) + "]";
      }
      for (int c = 0; c < ir_.nu; ++c) {
        const std::string entry = "in.B[i][" + std::to_string(r) + "][" + std::to_string(c) + "]";
        k.lines.push_back(idx("b", ir_.B.at(r, c).value_index) + " = " + entry + ";");
        sum += " + " + entry + " * in.uref[i][" + std::to_string(c) + "]";
      }
      k.lines.push_back(idx("g", r) + " = " + sum + ";");
    }
    return k;
  }

  // Row o of J x (or J' x) over the structural nonzeros: x[i] spelt by `element`, J's k-th
  // variable value by `value`.
  template <typename Element, typename Value>
  std::string product_row(const JacobianStructure& J, bool transposed, int o, Element element, Value value) const {
    const int in_size = transposed ? J.rows : J.cols;
    std::string sum;
    for (int i = 0; i < in_size; ++i) {
      const JacobianEntry& e = transposed ? J.at(i, o) : J.at(o, i);
      std::string term;
      switch (e.kind) {
        case EntryKind::kZero: continue;
        case EntryKind::kOne: term = element(i); break;
        case EntryKind::kConstant: term = literal(e.constant) + " * " + element(i); break;
        case EntryKind::kVariable: term = value(e.value_index) + " * " + element(i); break;
      }
      sum += (sum.empty() ? "" : " + ") + term;
    }
    return sum.empty() ? "Scalar(0)" : sum;
  }

  // One unrolled matrix-vector product; structural zeros vanish and ones need no multiply.
  // Products, weights and dots are `inline`: they run inside the condensing's O(Hp²) loops, and
  // left as calls (GCC's default for functions used in many places) they cost a third of it.
  Kernel product(const std::string& name, const std::string& comment, const JacobianStructure& J,
                 bool transposed, const std::string& values) const {
    Kernel k{comment, "inline void " + name + "(const Scalar* " + values + ", const Scalar* x, Scalar* y)", {}};
    k.lines.push_back("(void)" + values + "; (void)x;");
    const int out_size = transposed ? J.cols : J.rows;
    for (int o = 0; o < out_size; ++o) {
      k.lines.push_back(idx("y", o) + " = " +
                        product_row(J, transposed, o, [](int i) { return idx("x", i); },
                                    [&values](int v) { return idx(values, v); }) +
                        ";");
    }
    return k;
  }

  // Condensing stage by stage keeps the prediction matrix's columns state by state (row s holds
  // state s of every column), so that moving them through A_i, and the Hessian entries' dot
  // products, run along contiguous rows that the compiler vectorises across columns. Each
  // column's entries are the same expressions as apply_A's and dot_states' (the same values).
  // A's values are read into locals first: x might alias them, and GCC vectorises the loop only
  // without that.
  Kernel columns_product() const {
    Kernel k{"x[.][c] <- A x[.][c] for the columns c in [begin, end), in place (apply_A's expressions)",
             "inline void apply_A_columns(const Scalar* a, Scalar (*x)[kNumVariables], int begin, int end)",
             {"(void)a;"}};
    const auto value = [](int v) { return "a" + std::to_string(v); };
    for (int v = 0; v < ir_.A.num_variable; ++v) k.lines.push_back("const Scalar " + value(v) + " = " + idx("a", v) + ";");
    k.lines.push_back("for (int c = begin; c < end; ++c) {");
    const auto element = [](int i) { return "x[" + std::to_string(i) + "][c]"; };
    for (int o = 0; o < ir_.nx; ++o) {
      k.lines.push_back("  const Scalar y" + std::to_string(o) + " = " + product_row(ir_.A, false, o, element, value) + ";");
    }
    for (int o = 0; o < ir_.nx; ++o) k.lines.push_back("  x[" + std::to_string(o) + "][c] = y" + std::to_string(o) + ";");
    k.lines.push_back("}");
    return k;
  }

  Kernel columns_dot() const {
    Kernel k{"g' x[.][c], the state-by-state column c (dot_states' expression)",
             "inline Scalar dot_states_column(const Scalar* g, const Scalar (*x)[kNumVariables], int c)", {}};
    k.lines.push_back("return " + dot_sum(ir_.nx, [](int i) { return idx("g", i); },
                                          [](int i) { return "x[" + std::to_string(i) + "][c]"; }) + ";");
    return k;
  }

  Kernel weight(const std::string& name, const std::string& comment, const WeightMatrix& W) const {
    Kernel k{comment, "inline void " + name + "(const Scalar* x, Scalar* y)", {"(void)x;"}};
    for (int r = 0; r < W.size; ++r) {
      std::string sum;
      for (int c = 0; c < W.size; ++c) {
        const double w = W.at(r, c);
        if (w == 0) continue;
        sum += (sum.empty() ? "" : " + ") + (w == 1 ? idx("x", c) : literal(w) + " * " + idx("x", c));
      }
      k.lines.push_back(idx("y", r) + " = " + (sum.empty() ? "Scalar(0)" : sum) + ";");
    }
    return k;
  }

  // left[0] * right[0] + … + left[n-1] * right[n-1], each spelt by its function.
  template <typename Left, typename Right>
  static std::string dot_sum(int n, Left left, Right right) {
    std::string sum;
    for (int i = 0; i < n; ++i) sum += (i ? " + " : "") + left(i) + " * " + right(i);
    return sum;
  }

  Kernel dot(const std::string& name, int n) const {
    Kernel k{"x' y", "inline Scalar " + name + "(const Scalar* x, const Scalar* y)", {}};
    k.lines.push_back("return " + dot_sum(n, [](int i) { return idx("x", i); }, [](int i) { return idx("y", i); }) + ";");
    return k;
  }

  Kernel expand() const {
    Kernel k{"dense A_i and B_i from their per-stage values (for tests and tools)",
             "void expand_jacobians(const Scalar* a, const Scalar* b, Scalar A[kNumStates][kNumStates], "
             "Scalar B[kNumStates][kNumInputs])",
             {"(void)a; (void)b;"}};
    auto fill = [&](const JacobianStructure& J, const std::string& matrix, const std::string& values) {
      for (int r = 0; r < J.rows; ++r) {
        for (int c = 0; c < J.cols; ++c) {
          const JacobianEntry& e = J.at(r, c);
          std::string value;
          switch (e.kind) {
            case EntryKind::kZero: value = "Scalar(0)"; break;
            case EntryKind::kOne: value = "Scalar(1)"; break;
            case EntryKind::kConstant: value = literal(e.constant); break;
            case EntryKind::kVariable: value = idx(values, e.value_index); break;
          }
          k.lines.push_back(matrix + "[" + std::to_string(r) + "][" + std::to_string(c) + "] = " + value + ";");
        }
      }
    };
    fill(ir_.A, "A", "a");
    fill(ir_.B, "B", "b");
    return k;
  }
};

}  // namespace

std::vector<Kernel> emit_kernels(const ProblemIR& ir) { return KernelWriter(ir).all(); }

}  // namespace mpcgen
