// hinf_cases: the C++ side of tests/hinf_reference/test_hinf_reference.py. Reads game problems
// (and plain systems) as JSON and writes what rrl/hinf/game_riccati.h computes for each; json's
// dump() writes each double in its shortest form that reads back exactly (non-finite as null),
// so the Python side sees the doubles rrl produced.
//
// Usage: hinf_cases [FILE]      (no FILE, or "-": read standard input; output on stdout)
//
// Input: {"cases": [CASE, ...]} or a bare array of CASEs. Matrices are arrays of rows.
//   game CASE:   {"A", "B1", "B2", "Q", "R", "gamma", "tau" (number, or null / absent = +inf),
//                 "critical_gamma": {"lo", "hi", "tol"} (optional; each member optional, defaults
//                 as in the header), "norm_tol" (optional, default 1e-10)}
//   system CASE: {"system": {"A", "B", "C", "D" (optional)}, "norm_tol" (optional)}
// Output: {"results": [RESULT, ...]} in input order.
//   game RESULT: "solve": {"ok": true, "P", "K_u", "K_w", "residual", "symmetry_error",
//                "min_eig_P", "max_re_game_shifted"} or {"ok": false, "refusal": true when it
//                was NoStabilisingSolution, "error": message};
//                "sign": {"ok", "P"} or the same refusal form (solve_game_riccati_sign);
//                "closed_loop_hinf_norm": number (when "solve" succeeded) or {"error": ...};
//                "critical_gamma": number or {"error": ...} (when asked for).
//   system RESULT: "hinf_norm": number or {"error": ...}.
// Exit code 0, or 2 with a message on stderr for unreadable input.

#include <fstream>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "rrl/hinf/game_riccati.h"

namespace {

using Eigen::MatrixXd;
using nlohmann::json;
using rrl::hinf::GameProblem;

MatrixXd matrix_from(const json& rows) {
  if (!rows.is_array()) throw std::invalid_argument("a matrix must be an array of rows");
  const auto r = static_cast<Eigen::Index>(rows.size());
  const auto c = r ? static_cast<Eigen::Index>(rows[0].size()) : 0;
  MatrixXd M(r, c);
  for (Eigen::Index i = 0; i < r; ++i) {
    if (static_cast<Eigen::Index>(rows[i].size()) != c)
      throw std::invalid_argument("matrix rows of different lengths");
    for (Eigen::Index j = 0; j < c; ++j) M(i, j) = rows[i][j].get<double>();
  }
  return M;
}

json matrix_to(const MatrixXd& M) {
  json rows = json::array();
  for (Eigen::Index i = 0; i < M.rows(); ++i) {
    json row = json::array();
    for (Eigen::Index j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

GameProblem problem_from(const json& c) {
  GameProblem p;
  p.A = matrix_from(c.at("A"));
  p.B1 = matrix_from(c.at("B1"));
  p.B2 = matrix_from(c.at("B2"));
  p.Q = matrix_from(c.at("Q"));
  p.R = matrix_from(c.at("R"));
  p.gamma = c.at("gamma").get<double>();
  if (c.contains("tau") && !c["tau"].is_null()) p.tau = c["tau"].get<double>();
  return p;
}

// {"ok": false, ...} for an exception: a refusal (NoStabilisingSolution) or another error.
json failure(const std::exception& e, bool refusal) {
  return {{"ok", false}, {"refusal", refusal}, {"error", e.what()}};
}

json solve_entry(const GameProblem& p, rrl::hinf::GameSolution* out) {
  try {
    *out = rrl::hinf::solve_game_riccati(p);
  } catch (const rrl::hinf::NoStabilisingSolution& e) {
    return failure(e, true);
  } catch (const std::exception& e) {
    return failure(e, false);
  }
  return {{"ok", true},
          {"P", matrix_to(out->P)},
          {"K_u", matrix_to(out->K_u)},
          {"K_w", matrix_to(out->K_w)},
          {"residual", out->residual},
          {"symmetry_error", out->symmetry_error},
          {"min_eig_P", out->min_eig_P},
          {"max_re_game_shifted", out->max_re_game_shifted}};
}

json sign_entry(const GameProblem& p) {
  try {
    return {{"ok", true}, {"P", matrix_to(rrl::hinf::solve_game_riccati_sign(p))}};
  } catch (const rrl::hinf::NoStabilisingSolution& e) {
    return failure(e, true);
  } catch (const std::exception& e) {
    return failure(e, false);
  }
}

// Runs f() and returns its number, or {"error": message} if it throws.
template <class F>
json number_or_error(F f) {
  try {
    return f();
  } catch (const std::exception& e) {
    return {{"error", e.what()}};
  }
}

json game_result(const json& c) {
  const GameProblem p = problem_from(c);
  const double norm_tol = c.value("norm_tol", 1e-10);
  json r;
  rrl::hinf::GameSolution s;
  r["solve"] = solve_entry(p, &s);
  r["sign"] = sign_entry(p);
  if (r["solve"]["ok"].get<bool>())
    r["closed_loop_hinf_norm"] =
        number_or_error([&] { return rrl::hinf::closed_loop_hinf_norm(p, s.K_u, norm_tol); });
  if (c.contains("critical_gamma")) {
    const json& g = c["critical_gamma"];
    r["critical_gamma"] = number_or_error([&] {
      return rrl::hinf::critical_gamma(p, g.value("lo", 0.0), g.value("hi", 1.0),
                                       g.value("tol", 1e-9));
    });
  }
  return r;
}

json system_result(const json& c) {
  const json& s = c.at("system");
  const MatrixXd D = s.contains("D") ? matrix_from(s["D"]) : MatrixXd();
  return {{"hinf_norm", number_or_error([&] {
             return rrl::hinf::hinf_norm(matrix_from(s.at("A")), matrix_from(s.at("B")),
                                         matrix_from(s.at("C")), D, c.value("norm_tol", 1e-10));
           })}};
}

json read_input(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "-";
  if (path == "-") return json::parse(std::cin);
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path);
  return json::parse(in);
}

}  // namespace

int main(int argc, char** argv) {
  json input;
  try {
    input = read_input(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "hinf_cases: error: " << e.what() << "\n";
    return 2;
  }
  const json& cases = input.is_object() ? input["cases"] : input;
  json results = json::array();
  for (const json& c : cases) {
    try {
      results.push_back(c.contains("system") ? system_result(c) : game_result(c));
    } catch (const std::exception& e) {  // malformed case: report it in place, go on
      results.push_back({{"error", std::string("bad case: ") + e.what()}});
    }
  }
  std::cout << json{{"results", results}}.dump();
  std::cout << "\n";
  return 0;
}
