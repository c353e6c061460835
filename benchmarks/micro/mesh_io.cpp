// Parse throughput of the mesh readers from memory buffers (disk is not measured): OFF,
// OBJ and ASCII PLY text, binary PLY, binary and ASCII STL, on tori of about 1k, 10k and
// 100k triangles. Bytes/s is the file size over the parse time.

#include <benchmark/benchmark.h>

#include <array>
#include <charconv>
#include <cstdint>
#include <string>

#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/primitives.hpp"

namespace {

using namespace graspdb;

// Tori of 2 * M * N triangles, named by the nearest round count: 1k is 1,024 triangles, 10k is
// 10,000 and 100k is 102,400.
TriMesh torus(std::int64_t round_triangles) {
  const auto [m, n] = round_triangles <= 1000    ? std::array<int, 2>{32, 16}
                      : round_triangles <= 10000 ? std::array<int, 2>{100, 50}
                                                 : std::array<int, 2>{320, 160};
  return make_torus(0.1, 0.03, m, n);
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(1000)->Arg(10000)->Arg(100000)->ArgName("tris")->Unit(benchmark::kMicrosecond);
}

void append_float(std::string& out, double value) {
  char text[32];
  out.append(text, std::to_chars(text, text + sizeof text, static_cast<float>(value)).ptr);
}

// ASCII STL as CAD exporters write it: float precision, indented keywords.
std::string format_ascii_stl(const TriMesh& mesh) {
  std::string out = "solid torus\n";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto [a, b, c] = mesh.corners(t);
    const Vec3 normal = (b - a).cross(c - a).normalized();
    out += "  facet normal ";
    for (int k = 0; k < 3; ++k) {
      append_float(out, normal[k]);
      out += k < 2 ? ' ' : '\n';
    }
    out += "    outer loop\n";
    for (const Vec3* p : {&a, &b, &c}) {
      out += "      vertex ";
      for (int k = 0; k < 3; ++k) {
        append_float(out, (*p)[k]);
        out += k < 2 ? ' ' : '\n';
      }
    }
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid torus\n";
}

template <class Format, class Parse>
void run(benchmark::State& state, Format&& format, Parse&& parse) {
  const TriMesh mesh = torus(state.range(0));
  const std::string bytes = format(mesh);
  const std::span<const char> view(bytes.data(), bytes.size());
  for (auto _ : state) {
    TriMesh parsed = parse(view);
    benchmark::DoNotOptimize(parsed.triangles.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
  state.counters["file_bytes"] = static_cast<double>(bytes.size());
}

void BM_ParseOff(benchmark::State& state) {
  run(state, format_off, [](auto view) { return parse_off(view, "bench.off"); });
}

void BM_ParseObj(benchmark::State& state) {
  run(state, format_obj, [](auto view) { return parse_obj(view, "bench.obj"); });
}

void BM_ParsePlyAscii(benchmark::State& state) {
  run(
      state, [](const TriMesh& m) { return format_ply(m, PlyEncoding::ascii); },
      [](auto view) { return parse_ply(view, "bench.ply"); });
}

void BM_ParsePlyBinary(benchmark::State& state) {
  run(
      state, [](const TriMesh& m) { return format_ply(m, PlyEncoding::binary_little_endian); },
      [](auto view) { return parse_ply(view, "bench.ply"); });
}

void BM_ParsePlyBinaryBigEndian(benchmark::State& state) {
  run(
      state, [](const TriMesh& m) { return format_ply(m, PlyEncoding::binary_big_endian); },
      [](auto view) { return parse_ply(view, "bench.ply"); });
}

void BM_ParseStlBinary(benchmark::State& state) {
  run(
      state, [](const TriMesh& m) { return format_stl(m); },
      [](auto view) { return parse_stl(view, "bench.stl"); });
}

void BM_ParseStlAscii(benchmark::State& state) {
  run(state, format_ascii_stl, [](auto view) { return parse_stl(view, "bench.stl"); });
}

void BM_LoadMeshDispatchPlyBinary(benchmark::State& state) {
  run(
      state, [](const TriMesh& m) { return format_ply(m); },
      [](auto view) { return parse_mesh(view, "bench"); });
}

}  // namespace

BENCHMARK(BM_ParseOff)->Apply(sizes);
BENCHMARK(BM_ParseObj)->Apply(sizes);
BENCHMARK(BM_ParsePlyAscii)->Apply(sizes);
BENCHMARK(BM_ParsePlyBinary)->Apply(sizes);
BENCHMARK(BM_ParsePlyBinaryBigEndian)->Apply(sizes);
BENCHMARK(BM_ParseStlBinary)->Apply(sizes);
BENCHMARK(BM_ParseStlAscii)->Apply(sizes);
BENCHMARK(BM_LoadMeshDispatchPlyBinary)->Arg(100000)->ArgName("tris")->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
