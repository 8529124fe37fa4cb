// Reading and checking one large tessellated part (a UV sphere written as OBJ with 9 decimals):
// the exact checks on the integer-coordinate paths (decimal input) against the same sphere
// divided by a large prime, where every check runs on rationals (the baseline, same answers).
//
//   build/experiments/benchmarks/mesh_check_benchmark
// Arguments: rings (the sphere has rings * (rings - 1) + 2 vertices, about twice as many triangles).
#include "geometry/check_assembly.h"
#include "model/assembly.h"
#include "model/mesh_io.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace apart {
namespace {

std::string sphere_obj(int n) {
  std::string text = "v 0 0 1\n";
  char line[96];
  const double pi = std::acos(-1.0);
  for (int i = 1; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      double theta = pi * i / n, phi = 2 * pi * j / n;
      std::snprintf(line, sizeof line, "v %.9f %.9f %.9f\n", std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                    std::cos(theta));
      text += line;
    }
  text += "v 0 0 -1\n";
  auto index = [n](int i, int j) { return 2 + (i - 1) * n + (j % n); };
  auto face = [&](int a, int b, int c) {
    std::snprintf(line, sizeof line, "f %d %d %d\n", a, b, c);
    text += line;
  };
  for (int j = 0; j < n; ++j) face(1, index(1, j), index(1, j + 1));
  for (int i = 1; i < n - 1; ++i)
    for (int j = 0; j < n; ++j) {
      face(index(i, j), index(i + 1, j), index(i + 1, j + 1));
      face(index(i, j), index(i + 1, j + 1), index(i, j + 1));
    }
  for (int j = 0; j < n; ++j) face(index(n - 1, j + 1), index(n - 1, j), (n - 1) * n + 2);
  return text;
}

Assembly one_part(TriangleMesh mesh) {
  Assembly a;
  a.units = "mm";
  Part ball;
  ball.name = "ball";
  ball.solids.push_back(std::move(mesh));
  a.parts.push_back(std::move(ball));
  place_geometry(a);
  return a;
}

void BM_ReadObj(benchmark::State& state) {
  const std::string text = sphere_obj(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(parse_mesh(text, "obj", "sphere.obj"));
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}

void check(benchmark::State& state, bool rational) {
  TriangleMesh mesh = parse_mesh(sphere_obj(static_cast<int>(state.range(0))), "obj", "sphere.obj");
  if (rational)
    for (Vec3& p : mesh.vertices) p = Rational(1, mpz_class("2305843009213693951")) * p;
  const Assembly a = one_part(std::move(mesh));
  for (auto _ : state) {
    AssemblyCheck c = check_assembly(a);
    if (!c.valid()) state.SkipWithError("the sphere is not valid");
    benchmark::DoNotOptimize(c);
  }
  state.counters["vertices"] = static_cast<double>(a.parts[0].solids[0].vertices.size());
  state.counters["triangles"] = static_cast<double>(a.parts[0].solids[0].triangles.size());
}

void BM_Check_Decimal(benchmark::State& state) { check(state, false); }
void BM_Check_Rational(benchmark::State& state) { check(state, true); }

BENCHMARK(BM_ReadObj)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Check_Decimal)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Check_Rational)->Arg(100)->Arg(300)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace apart

BENCHMARK_MAIN();
