// VF-Ray against the reference on the hard scenes, and its bookkeeping: options, memory
// report, face-creation statistics, out-of-order pieces, several frames.
#include "vfray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory_resource>
#include <set>

#include "../common/cell_topology.h"
#include "../common/error.h"
#include "../common/hard_scenes.h"
#include "../common/synthetic.h"
#include "../reference/compare.h"
#include "../reference/reference.h"
#include "vfray_structures.h"

namespace umvr {
namespace {

// precision=float against the double reference on the hard scenes (max abs difference per
// channel). Measured 5.0e-6 on the worst scene (ushape: the float depth planes of thick,
// long rays), 7e-7 or less on the others; the bound leaves a 4x margin.
constexpr double kFloatBound = 2e-5;

std::unique_ptr<Renderer> makeWith(std::vector<std::string> keyValues) {
  Options o = Options::parse(keyValues);
  auto r = makeVfRay(o);
  o.requireAllUsed("vfray");
  return r;
}

HardScene sceneOf(std::string name, Mesh mesh, Vec3 dir, int size) {
  finalizeMesh(mesh, name);
  View v = fitView(mesh, dir, {0, 1, 0}, size, size);
  const auto [lo, hi] = mesh.scalarRange();
  TransferFunction tf = TransferFunction::preset("default", lo, hi, mesh.bounds().diagonal());
  return {name, "hand-made", std::move(mesh), v, std::move(tf), false};
}

// Disjoint tets along the view (+z) whose visible faces, sorted by nearest vertex depth (the
// paper's order; the screen order mixes them otherwise), do not arrive in depth order at every
// pixel: A [0,1] and B [2,3] are small and flat-fronted,
// C's front face is tilted so that its nearest vertex (depth 1.5) is ahead of B although C
// is behind B (~4.6) where they overlap: B arrives last, in the gap between A and C. D
// lies in front of C's far part but is sorted after C: it is composited in front.
HardScene outOfOrderScene() {
  Mesh m;
  m.cellType = CellType::Tet;
  auto tet = [&](std::vector<Vec3> p) {
    const std::uint32_t base = std::uint32_t(m.points.size());
    for (const Vec3& q : p) {
      m.points.push_back(q);
      m.scalars.push_back(0.3 * q.x + 0.2 * q.y + 0.1 * q.z);
    }
    for (std::uint32_t k = 0; k < 4; ++k) m.cells.push_back(base + k);
  };
  tet({{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}, {0, 0, 1}});
  tet({{-1, -1, 2}, {1, -1, 2}, {0, 1, 2}, {0, 0, 3}});
  tet({{-1, -1, 5}, {1, -1, 5}, {0, 8, 1.5}, {0, 0, 7}});
  tet({{-0.5, 2.5, 2.5}, {0.5, 2.5, 2.5}, {0, 3.5, 2.5}, {0, 3, 3}});
  return sceneOf("out-of-order", std::move(m), {0, 0, 1}, 65);
}

TEST(VfRay, HardScenesMatchReference) {
  std::printf("%-20s %10s %9s %8s %8s %6s\n", "scene", "maxDiff", "steps", "degen", "created", "defer");
  for (const HardScene& scene : hardScenes(33)) {
    CountingResource memory;
    auto vf = makeWith({});
    const Agreement a = compareWithReference(*vf, memory, scene, IntegratorKind::Exact);
    std::printf("%-20s %10.2e %9llu %8llu %8llu %6.0f\n", scene.name.c_str(), a.maxAbsDiff,
                (unsigned long long)a.stats.cellSteps, (unsigned long long)a.stats.degenerateEvents,
                (unsigned long long)a.stats.facesCreated, a.stats.extra.at("deferredPixels"));
    EXPECT_LE(a.maxAbsDiff, 1e-6) << scene.name;
    EXPECT_EQ(a.stats.unresolvedPixels, 0u) << scene.name;
    EXPECT_EQ(a.stats.nanPixels, 0u) << scene.name;
    EXPECT_GT(a.stats.rays, 0u) << scene.name;
    if (scene.degenerateView) {
      EXPECT_GT(a.stats.degenerateEvents, 0u) << scene.name;
    }
  }
}

TEST(VfRay, FloatPrecisionWithinMeasuredBound) {
  double worst = 0;
  for (const HardScene& scene : hardScenes(33)) {
    CountingResource memory;
    auto vf = makeWith({"precision=float"});
    const Agreement a = compareWithReference(*vf, memory, scene, IntegratorKind::Exact);
    std::printf("float %-20s %10.2e\n", scene.name.c_str(), a.maxAbsDiff);
    worst = std::max(worst, a.maxAbsDiff);
    EXPECT_LE(a.maxAbsDiff, kFloatBound) << scene.name;
    EXPECT_EQ(a.stats.unresolvedPixels, 0u) << scene.name;
  }
  std::printf("float worst %.3g\n", worst);
}

TEST(VfRay, OutOfOrderPiecesAreCompositedInDepthOrder) {
  const HardScene scene = outOfOrderScene();
  for (const char* order : {"faceOrder=depth", "faceOrder=screen"})
    for (const char* precision : {"precision=double", "precision=float"}) {
      const std::string what = std::string(order) + " " + precision;
      CountingResource memory;
      auto vf = makeWith({order, precision});
      const Agreement a = compareWithReference(*vf, memory, scene, IntegratorKind::Exact);
      EXPECT_GT(a.stats.extra.at("deferredPixels"), 0) << what;
      EXPECT_GT(a.stats.extra.at("deferredPieces"), a.stats.extra.at("deferredPixels")) << what;
      EXPECT_LE(a.maxAbsDiff, std::string(precision) == "precision=float" ? kFloatBound : 1e-6) << what;
      EXPECT_EQ(a.stats.unresolvedPixels, 0u) << what;
    }
}

void expectMemoryAgrees(const Renderer& r, const CountingResource& memory, const std::string& what);

// Every option that changes how faces are found or kept gives the default's image bit for
// bit, on one thread and on several.
TEST(VfRay, FaceOptionsGiveTheSameImage) {
  for (const HardScene& scene : hardScenes(33)) {
    const Integrator integrator(IntegratorKind::Exact, scene.tf);
    auto renderWith = [&](const std::vector<std::string>& opts, int threads, FrameStats& stats,
                          std::unique_ptr<Renderer>& r, CountingResource& memory) {
      r = makeWith(opts);
      r->setThreads(threads);
      r->setStatistics(true);  // the histogram below
      r->prepare(scene.mesh, memory);
      Image image(scene.view.imageWidth, scene.view.imageHeight);
      r->render(scene.view, integrator, image, stats);
      return image;
    };
    CountingResource m0;
    std::unique_ptr<Renderer> plain;
    FrameStats s0;
    const Image i0 = renderWith({}, 1, s0, plain, m0);
    EXPECT_EQ(plain->memory().find("neighbours"), nullptr);
    const MemoryReport plainReport = plain->memory();
    for (const auto& opts :
         {std::vector<std::string>{"neighbours=1"}, {"keepFaces=1"}, {"keepFaces=1024"}, {"faceStore=recycle"}})
      for (const int threads : {1, 2}) {
        const std::string what = scene.name + " " + opts[0] + " threads=" + std::to_string(threads);
        CountingResource m1;
        std::unique_ptr<Renderer> r;
        FrameStats s1;
        const Image i1 = renderWith(opts, threads, s1, r, m1);
        EXPECT_EQ(maxAbsDifference(i0, i1), 0.0) << what;
        EXPECT_EQ(s1.rays, s0.rays) << what;
        EXPECT_EQ(s1.unresolvedPixels, 0u) << what;
        const MemoryReport report = r->memory();  // find() points into it
        if (opts[0] == "neighbours=1") {
          if (threads == 1) {
            EXPECT_EQ(s0.facesCreated, s1.facesCreated) << what;
          }
          const MemoryEntry* n = report.find("neighbours");
          ASSERT_NE(n, nullptr);
          EXPECT_EQ(n->currentBytes, scene.mesh.cellCount() * trianglesPerCell(scene.mesh.cellType) * 4);
          continue;
        }
        if (opts[0] == "faceStore=recycle") {
          // The paper's buffer, grown by the paper's rule from fewer creations: never more bytes.
          const MemoryEntry* faces = report.find("computedFaces");
          ASSERT_NE(faces, nullptr);
          EXPECT_EQ(faces->lifetime, Lifetime::PerFrame) << what;
          if (threads == 1) {
            EXPECT_LE(s1.facesCreated, s0.facesCreated) << what;
            EXPECT_LE(faces->peakBytes, plainReport.find("computedFaces")->peakBytes) << what;
            EXPECT_LE(report.peakTotalBytes, plainReport.peakTotalBytes) << what;
          }
          continue;
        }
        // The ring is allocated once, at most its budget, for the whole frame.
        const std::size_t budget = std::stoul(opts[0].substr(10)) * 1024;
        const std::size_t ring = budget / sizeof(vfray::ComputedFace<double>) * sizeof(vfray::ComputedFace<double>);
        const MemoryEntry* faces = report.find("computedFaces");
        ASSERT_NE(faces, nullptr);
        EXPECT_EQ(faces->currentBytes, ring * std::size_t(threads)) << what;
        EXPECT_EQ(faces->peakBytes, ring * std::size_t(threads)) << what;
        EXPECT_EQ(faces->lifetime, Lifetime::PerFrame) << what;
        if (opts[0] == "keepFaces=1") continue;  // smaller than one visible face's set: creates more
        // Face counts compare on one thread only: threads share faceSlots, and a slot another
        // thread took over makes a face be created again, as often as the schedule decides.
        if (threads == 1) {
          EXPECT_LE(s1.facesCreated, s0.facesCreated) << what;
          // Every face the frame needs fits: each is created exactly once.
          std::uint64_t distinct = 0;
          for (const std::uint64_t h : s1.faceCreationHistogram) distinct += h;
          EXPECT_EQ(s1.facesCreated, distinct) << what;
          EXPECT_EQ(s1.faceCreationHistogram.size(), 2u) << what;
        }
      }
  }
}

// The two orders of the visible faces sort by their own keys, ties by the face.
TEST(VfRay, VisibleFacesSortByTheChosenOrder) {
  std::pmr::vector<vfray::VisibleFace<double>> faces;
  faces.push_back({3.0, 7, 1});
  faces.push_back({1.0, 5, 9});
  faces.push_back({2.0, 4, 1});
  faces.push_back({1.0, 2, 9});
  auto keys = [&] {
    std::vector<std::uint32_t> k;
    for (const auto& f : faces) k.push_back(f.key);
    return k;
  };
  vfray::sortVisibleFaces(faces, vfray::FaceOrder::Depth);
  EXPECT_EQ(keys(), (std::vector<std::uint32_t>{2, 5, 4, 7}));
  vfray::sortVisibleFaces(faces, vfray::FaceOrder::Screen);  // screen key, then depth, then key
  EXPECT_EQ(keys(), (std::vector<std::uint32_t>{4, 7, 2, 5}));
}

// The paper's depth order and the default screen order cast the same rays through the same
// faces: the same image bit for bit, the same faces created (one thread; with two, a slot
// taken over by the other thread is created again as the schedule decides) and the same
// memory, on every hard scene and the out-of-order one (whose pixels need the deferral).
TEST(VfRay, FaceOrderChangesNeitherImageNorFacesNorMemory) {
  std::vector<HardScene> scenes = hardScenes(33);
  scenes.push_back(outOfOrderScene());
  for (const HardScene& scene : scenes) {
    const Integrator integrator(IntegratorKind::Exact, scene.tf);
    for (const int threads : {1, 2}) {
      Image images[2] = {Image(scene.view.imageWidth, scene.view.imageHeight),
                         Image(scene.view.imageWidth, scene.view.imageHeight)};
      FrameStats stats[2];
      std::uint64_t peak[2];
      const char* orders[2] = {"faceOrder=screen", "faceOrder=depth"};
      for (int k = 0; k < 2; ++k) {
        CountingResource memory;
        auto r = makeWith({orders[k]});
        r->setThreads(threads);
        r->prepare(scene.mesh, memory);
        r->render(scene.view, integrator, images[k], stats[k]);
        peak[k] = r->memory().peakTotalBytes;
        // With two threads the report's peak is the lanes' peaks summed, an upper bound of
        // what the lanes held at one moment, which the schedule decides.
        if (threads == 1) expectMemoryAgrees(*r, memory, scene.name + " " + orders[k]);
      }
      const std::string what = scene.name + " threads=" + std::to_string(threads);
      EXPECT_EQ(maxAbsDifference(images[0], images[1]), 0.0) << what;
      EXPECT_EQ(stats[0].rays, stats[1].rays) << what;
      EXPECT_EQ(stats[0].cellSteps, stats[1].cellSteps) << what;
      EXPECT_EQ(stats[0].unresolvedPixels, 0u) << what;
      if (threads == 1) {
        EXPECT_EQ(stats[0].facesCreated, stats[1].facesCreated) << what;
        EXPECT_EQ(peak[0], peak[1]) << what;
      }
    }
  }
}

// A ring smaller than one visible face's set still gives the image (faces are created again
// after eviction) and creates more faces than a ring that holds them all.
TEST(VfRay, SmallFaceRingCreatesFacesAgain) {
  const Mesh mesh = makeShape("cube", 10, GridSplit::Tet5);
  const View view = fitView(mesh, {-0.3, -0.4, -1}, {0, 1, 0}, 48, 48);
  const Integrator integrator(IntegratorKind::Exact, TransferFunction::preset("default", 0, 1, 2));
  std::uint64_t created[3];
  Image images[3] = {Image(48, 48), Image(48, 48), Image(48, 48)};
  const std::vector<std::string> opts[3] = {{}, {"keepFaces=1"}, {"keepFaces=1024"}};
  for (int k = 0; k < 3; ++k) {
    CountingResource memory;
    auto r = makeWith(opts[k]);
    r->prepare(mesh, memory);
    FrameStats stats;
    r->render(view, integrator, images[k], stats);
    created[k] = stats.facesCreated;
    expectMemoryAgrees(*r, memory, opts[k].empty() ? "default" : opts[k][0]);
  }
  EXPECT_EQ(maxAbsDifference(images[0], images[1]), 0.0);
  EXPECT_EQ(maxAbsDifference(images[0], images[2]), 0.0);
  EXPECT_GT(created[1], created[2]);
  EXPECT_GT(created[0], created[2]);
}

void expectMemoryAgrees(const Renderer& r, const CountingResource& memory, const std::string& what) {
  const MemoryReport report = r.memory();
  auto near = [](std::uint64_t a, std::uint64_t b) { return double(a > b ? a - b : b - a) <= 0.01 * double(std::max(a, b)); };
  for (const MemoryEntry& e : report.entries) {
    const auto* n = memory.find(e.name);
    if (!n) {
      EXPECT_EQ(e.peakBytes, 0u) << what << " " << e.name;
      continue;
    }
    EXPECT_TRUE(near(e.currentBytes, n->currentBytes())) << what << " " << e.name << ": " << e.currentBytes << " vs " << n->currentBytes();
    EXPECT_TRUE(near(e.peakBytes, n->peakBytes())) << what << " " << e.name << ": " << e.peakBytes << " vs " << n->peakBytes();
  }
  for (const auto* n : memory.structures())
    if (n->peakBytes() > 0) {
      EXPECT_NE(report.find(n->name()), nullptr) << what << " unreported " << n->name();
    }
  EXPECT_TRUE(near(report.currentBytes(), memory.currentBytes())) << what;
  EXPECT_TRUE(near(report.peakTotalBytes, memory.peakBytes()))
      << what << ": " << report.peakTotalBytes << " vs " << memory.peakBytes();
}

TEST(VfRay, MemoryReportMatchesCountingResource) {
  std::vector<HardScene> scenes;
  for (HardScene& s : hardScenes(33))
    if (s.name == "tet6-diagonal" || s.name == "cavity" || s.name == "ushape" || s.name == "hex-nonplanar")
      scenes.push_back(std::move(s));
  scenes.push_back(outOfOrderScene());
  for (const HardScene& scene : scenes)
    for (const auto& opts :
         {std::vector<std::string>{}, {"neighbours=1"}, {"precision=float"}, {"keepFaces=1"}, {"faceStore=recycle"}}) {
      CountingResource memory;
      auto vf = makeWith(opts);
      compareWithReference(*vf, memory, scene, IntegratorKind::Exact);
      expectMemoryAgrees(*vf, memory, scene.name + (opts.empty() ? "" : " " + opts[0]));
      const MemoryReport report = vf->memory();
      ASSERT_NE(report.find("computedFaces"), nullptr);
      const bool kept = !opts.empty() && (opts[0] == "keepFaces=1" || opts[0] == "faceStore=recycle");
      EXPECT_EQ(report.find("computedFaces")->lifetime, kept ? Lifetime::PerFrame : Lifetime::PerVisibleFace);
      EXPECT_EQ(report.find("faceSlots")->currentBytes, scene.mesh.cellCount() * trianglesPerCell(scene.mesh.cellType) * 4);
    }
}

// The histogram is a statistics frame's alone: a frame without statistics counts nothing and
// holds no counters, and draws the same image with the same work.
TEST(VfRay, HistogramOnlyInStatisticsFrames) {
  for (const HardScene& scene : hardScenes(33, CellType::Tet)) {
    if (scene.name != "tet5-axis" && scene.name != "components") continue;
    const Integrator integrator(IntegratorKind::Exact, scene.tf);
    CountingResource memory;
    auto vf = makeWith({});
    vf->prepare(scene.mesh, memory);
    Image plain(scene.view.imageWidth, scene.view.imageHeight), counted = plain, again = plain;
    FrameStats s0, s1, s2;
    vf->render(scene.view, integrator, plain, s0);
    EXPECT_TRUE(s0.faceCreationHistogram.empty()) << scene.name;
    EXPECT_EQ(vf->memory().statisticsPeakBytes, 0u) << scene.name;
    vf->setStatistics(true);
    vf->render(scene.view, integrator, counted, s1);
    vf->setStatistics(false);
    vf->render(scene.view, integrator, again, s2);
    EXPECT_FALSE(s1.faceCreationHistogram.empty()) << scene.name;
    EXPECT_GT(vf->memory().statisticsPeakBytes, 0u) << scene.name;
    EXPECT_TRUE(s2.faceCreationHistogram.empty()) << scene.name;
    EXPECT_EQ(maxAbsDifference(plain, counted), 0.0) << scene.name;
    EXPECT_EQ(maxAbsDifference(plain, again), 0.0) << scene.name;
    EXPECT_EQ(s0.cellSteps, s1.cellSteps) << scene.name;
    EXPECT_EQ(s0.facesCreated, s1.facesCreated) << scene.name;
  }
}

// Every face a ray leaves a cell through is created at least once in the frame; with the
// tet meshes' unique exit per cell, the distinct faces created are the (cell, face) pairs
// whose triangle holds some pixel centre as a back face, found here by brute force.
TEST(VfRay, CreationHistogramCountsDistinctFaces) {
  for (const HardScene& scene : hardScenes(33, CellType::Tet)) {
    if (scene.name != "tet5-axis" && scene.name != "tunnel-oblique" && scene.name != "components") continue;
    CountingResource memory;
    auto vf = makeWith({});
    vf->setStatistics(true);
    const Agreement a = compareWithReference(*vf, memory, scene, IntegratorKind::Exact);
    std::uint64_t distinct = 0, weighted = 0;
    for (std::size_t k = 0; k < a.stats.faceCreationHistogram.size(); ++k) {
      distinct += a.stats.faceCreationHistogram[k];
      weighted += k * a.stats.faceCreationHistogram[k];
    }
    EXPECT_EQ(weighted, a.stats.facesCreated) << scene.name;

    const Camera camera(scene.view);
    std::vector<P2> uv;
    for (const Vec3& p : scene.mesh.points) {
      const Vec3 q = camera.project(p);
      uv.push_back({q.x, q.y});
    }
    std::set<std::uint64_t> crossed;
    std::uint64_t ignored = 0;
    for (std::uint32_t c = 0; c < scene.mesh.cellCount(); ++c) {
      Tri tris[12];
      const int n = cellTriangles(scene.mesh, c, tris);
      for (int t = 0; t < n; ++t) {
        const Tri& tr = tris[t];
        const P2 a = uv[tr[0]], b = uv[tr[1]], d = uv[tr[2]];
        PixelRange r;
        if (!pixelRange(std::min({a.u, b.u, d.u}), std::max({a.u, b.u, d.u}), std::min({a.v, b.v, d.v}),
                        std::max({a.v, b.v, d.v}), scene.view.imageWidth, scene.view.imageHeight, r))
          continue;
        for (int j = r.j0; j <= r.j1; ++j)
          for (int i = r.i0; i <= r.i1; ++i)
            if (triangleHit(tr[0], a, tr[1], b, tr[2], d, Camera::pixelCenter(i, j), ignored) == 1)
              crossed.insert(std::uint64_t(c) * 12 + t);
      }
    }
    EXPECT_EQ(distinct, crossed.size()) << scene.name;
    EXPECT_GT(a.stats.facesCreated, distinct) << scene.name << ": faces are re-created across visible faces";
    EXPECT_GT(a.stats.extra.at("visibleFaces"), 0);
    EXPECT_GT(a.stats.extra.at("maxComputedFaces"), 0);
    EXPECT_GT(a.stats.extra.at("pixelsPerVisibleFace"), 0);
  }
}

// Several frames on one prepared renderer: stale face slots from earlier frames must not be
// taken for valid ones, and per-frame structures follow the image size.
TEST(VfRay, SeveralFramesOnOnePreparation) {
  HardScene scene = hardScenes(33)[6];  // tunnel-oblique
  CountingResource memory;
  auto vf = makeWith({});
  vf->prepare(scene.mesh, memory);
  const Integrator integrator(IntegratorKind::Exact, scene.tf);
  const std::vector<std::pair<Vec3, std::pair<int, int>>> views = {
      {{-0.31, -0.47, -0.83}, {33, 33}}, {{0.2, 0.9, -0.3}, {40, 24}}, {{-0.31, -0.47, -0.83}, {17, 29}}};
  for (const auto& [dir, size] : views) {
    const View view = fitView(scene.mesh, dir, {0, 1, 0}, size.first, size.second);
    Image got(size.first, size.second), want(size.first, size.second);
    FrameStats stats, refStats;
    vf->render(view, integrator, got, stats);
    CountingResource refMemory;
    ReferenceRenderer ref;
    ref.prepare(scene.mesh, refMemory);
    ref.render(view, integrator, want, refStats);
    EXPECT_LE(maxAbsDifference(got, want), 1e-6);
    EXPECT_EQ(stats.unresolvedPixels, 0u);
    EXPECT_EQ(stats.rays, refStats.rays);
    expectMemoryAgrees(*vf, memory, "frame");
    EXPECT_EQ(vf->memory().find("pixelDepths"), nullptr);
  }
}

// No structure per pixel: on a convex mesh (one piece per pixel) the frame's memory is the
// same at every image size; where rays re-enter, only their pieces are paid for.
TEST(VfRay, MemoryGrowsWithTheImageOnlyByReentry) {
  const auto peakAt = [](const Mesh& mesh, int size, double& deferredPieces) {
    const View view = fitView(mesh, {-0.3, -0.4, -1}, {0, 1, 0}, size, size);
    CountingResource memory;
    auto vf = makeWith({});
    vf->prepare(mesh, memory);
    Image image(size, size);
    FrameStats stats;
    vf->render(view, Integrator(IntegratorKind::Exact, TransferFunction::preset("default", 0, 1, 2)), image, stats);
    deferredPieces = stats.extra.at("deferredPieces");
    EXPECT_GE(vf->memory().find("pixelPieces")->currentBytes, std::uint64_t(deferredPieces) * 48);
    return memory.peakBytes();
  };
  double pieces = 0;
  const Mesh convex = makeShape("cube", 4, GridSplit::Tet5);
  const std::uint64_t small = peakAt(convex, 16, pieces);
  EXPECT_EQ(pieces, 0);
  EXPECT_EQ(peakAt(convex, 128, pieces), small);
  const Mesh tunnel = makeShape("tunnel", 6, GridSplit::Tet5);
  const std::uint64_t tunnelSmall = peakAt(tunnel, 16, pieces);
  const double piecesSmall = pieces;
  EXPECT_GT(peakAt(tunnel, 64, pieces), tunnelSmall);
  EXPECT_GT(pieces, piecesSmall);
}

// faceStore=recycle on random visible faces: no record created for the current visible face
// is overwritten before it ends, every index returned is inside the store, and the buffer
// grows exactly when, and to what, the paper's store grows for the same creations.
TEST(VfRay, RecycledStoreKeepsTheCurrentFacesAndThePapersSize) {
  std::pmr::monotonic_buffer_resource pool;
  vfray::FaceStore<double> paper(&pool), recycle(&pool);
  recycle.policy = vfray::StorePolicy::Recycle;
  paper.startFrame();
  recycle.startFrame();
  std::uint32_t seed = 12345;
  auto random = [&](std::uint32_t n) { return ((seed = seed * 1664525u + 1013904223u) >> 8) % n; };
  std::uint32_t owner = 0;
  for (int face = 0; face < 3000; ++face) {
    paper.startVisibleFace();
    recycle.startVisibleFace();
    // Mostly small sets, now and then one larger than the store so far.
    const std::uint32_t n = random(20) == 0 ? 100 + random(900) : random(200);
    std::set<std::uint32_t> current;
    for (std::uint32_t k = 0; k < n; ++k) {
      vfray::ComputedFace<double> f{};
      f.owner = ++owner;
      paper.add(f);
      const std::uint32_t at = recycle.add(f);
      ASSERT_LT(at, recycle.faces.v.size());
      ASSERT_TRUE(current.insert(at).second) << "face " << face << ": record " << at << " overwritten";
    }
    for (const std::uint32_t at : current) ASSERT_GE(recycle.faces.v[at].owner, owner - n + 1);
    ASSERT_EQ(recycle.faces.v.capacity(), paper.faces.v.capacity()) << "face " << face;
    ASSERT_EQ(recycle.faces.peakBytes, paper.faces.peakBytes) << "face " << face;
  }
  EXPECT_GT(recycle.faces.v.capacity(), 256u);  // it grew at least once
}

TEST(VfRay, OptionsAreChecked) {
  EXPECT_THROW(makeWith({"bogus=1"}), InputError);
  EXPECT_THROW(makeWith({"precision=half"}), InputError);
  EXPECT_THROW(makeWith({"neighbours=maybe"}), InputError);
  EXPECT_THROW(makeWith({"keepFaces=-1"}), InputError);
  EXPECT_THROW(makeWith({"keepFaces=lots"}), InputError);
  EXPECT_THROW(makeWith({"keepFaces=1048577"}), InputError);
  EXPECT_THROW(makeWith({"faceOrder=random"}), InputError);
  EXPECT_THROW(makeWith({"faceStore=lru"}), InputError);
  EXPECT_THROW(makeWith({"faceStore=recycle", "keepFaces=8"}), InputError);  // two store policies
  EXPECT_NO_THROW(makeWith({"precision=float", "neighbours=1", "keepFaces=8", "faceOrder=depth"}));
  EXPECT_NO_THROW(makeWith({"precision=float", "faceStore=recycle", "faceOrder=depth"}));
  auto r = makeWith({});
  EXPECT_EQ(r->name(), "vfray");
  EXPECT_TRUE(r->capabilities().hexes);
  EXPECT_TRUE(r->capabilities().robustDegeneracies);
}

}  // namespace
}  // namespace umvr
