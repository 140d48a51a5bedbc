// The allocation-free forms really are allocation-free: rne(model, q, qd, qdd, options, data),
// inertia(model, q, options, crba_data), gravload(model, q, G), jacob0/jacobe(model, q, J) and
// coriolis(model, q, qd, C) with preallocated inputs make no heap allocation per call.
//
// Two kinds of heap allocation have to be seen, so this file counts both for the whole
// dynamics_tests binary (the replacements only count and pass straight through, with relaxed
// atomics, so they are correct for every other test in the binary and for any thread):
//  * operator new/delete, every form (plain, array, sized, aligned, nothrow), replaced here: what
//    std::vector, std::string, std::function and friends use;
//  * malloc and its family, interposed here (glibc supports replacing them by ELF interposition;
//    they forward to glibc's own __libc_* functions). Eigen allocates a VecX/MatX with malloc, not
//    operator new, so counting operator new alone would miss the most likely culprit, a
//    dynamic-size temporary. Under AddressSanitizer (which owns malloc) only operator new is
//    counted.
#include <atomic>
#include <catch2/catch.hpp>
#include <cerrno>
#include <cstdlib>
#include <new>
#include <sstream>
#include <string>

#include "dynlab/dynamics/coriolis.hpp"
#include "dynlab/dynamics/gravity.hpp"
#include "dynlab/dynamics/inertia_matrix.hpp"
#include "dynlab/dynamics/newton_euler.hpp"
#include "dynlab/kinematics/jacobian.hpp"
#include "dynlab/model/robot_file.hpp"
#include "test_support.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define DYNLAB_TEST_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer) || \
    __has_feature(thread_sanitizer)
#define DYNLAB_TEST_COUNT_MALLOC 0
#endif
#endif
#ifndef DYNLAB_TEST_COUNT_MALLOC
#define DYNLAB_TEST_COUNT_MALLOC 1
#endif

namespace {

struct Counter {
  std::atomic<unsigned long long> count{0}, bytes{0};
  void add(std::size_t size) noexcept {
    count.fetch_add(1, std::memory_order_relaxed);
    bytes.fetch_add(size, std::memory_order_relaxed);
  }
};
Counter new_calls;     // operator new, any form
Counter malloc_calls;  // malloc, calloc, realloc, the aligned forms (operator new lands here too)

}  // namespace

#if DYNLAB_TEST_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);

void* malloc(std::size_t size) noexcept {
  malloc_calls.add(size);
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  malloc_calls.add(count * size);
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  malloc_calls.add(size);
  return __libc_realloc(p, size);
}
void free(void* p) noexcept {
  __libc_free(p);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  malloc_calls.add(size);
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  malloc_calls.add(size);
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  if (alignment < sizeof(void*) || (alignment & (alignment - 1)) != 0) return EINVAL;
  malloc_calls.add(size);
  void* p = __libc_memalign(alignment, size);
  if (!p) return ENOMEM;
  *out = p;
  return 0;
}
}  // extern "C"
#endif

namespace {

void* allocate(std::size_t size) noexcept {
  new_calls.add(size);
  return std::malloc(size == 0 ? 1 : size);
}

void* allocate_aligned(std::size_t size, std::align_val_t alignment) noexcept {
  new_calls.add(size);
  std::size_t a = static_cast<std::size_t>(alignment);
  if (a < sizeof(void*)) a = sizeof(void*);  // posix_memalign's minimum
  void* p = nullptr;
  return posix_memalign(&p, a, size == 0 ? 1 : size) == 0 ? p : nullptr;
}

/// The throwing forms: retry through the new-handler, then throw, as the standard's do.
template <typename Allocate>
void* allocate_or_throw(Allocate&& attempt) {
  for (;;) {
    if (void* p = attempt()) return p;
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}

}  // namespace

void* operator new(std::size_t size) {
  return allocate_or_throw([&] { return allocate(size); });
}
void* operator new[](std::size_t size) {
  return allocate_or_throw([&] { return allocate(size); });
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return allocate(size);
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return allocate_or_throw([&] { return allocate_aligned(size, alignment); });
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return allocate_or_throw([&] { return allocate_aligned(size, alignment); });
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocate_aligned(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return allocate_aligned(size, alignment);
}

void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}

using namespace dynlab;

namespace {

struct Allocations {
  unsigned long long news = 0, new_bytes = 0;        // operator new
  unsigned long long mallocs = 0, malloc_bytes = 0;  // malloc family (includes operator new's)
  bool none() const { return news == 0 && mallocs == 0; }
};

Allocations snapshot() {
  return {new_calls.count.load(std::memory_order_relaxed),
          new_calls.bytes.load(std::memory_order_relaxed),
          malloc_calls.count.load(std::memory_order_relaxed),
          malloc_calls.bytes.load(std::memory_order_relaxed)};
}

constexpr int calls_counted = 100;

/// The heap allocations that `calls` calls of f make (after one warm-up call that is not counted).
template <typename F>
Allocations allocations_of(F&& f, int calls = calls_counted) {
  f();  // warm-up: anything lazily initialised may allocate once
  const Allocations before = snapshot();
  for (int k = 0; k < calls; ++k) f();
  const Allocations after = snapshot();
  return {after.news - before.news, after.new_bytes - before.new_bytes,
          after.mallocs - before.mallocs, after.malloc_bytes - before.malloc_bytes};
}

std::string describe(const std::string& call, const std::string& model, const Allocations& a) {
  std::ostringstream out;
  out << call << " on " << model << " made " << a.news << " operator new call(s) (" << a.new_bytes
      << " bytes) and " << a.mallocs << " malloc-family call(s) (" << a.malloc_bytes
      << " bytes) in " << calls_counted << " calls after a warm-up call";
  if (!a.none())
    out << " -- HEAP ALLOCATION in the allocation-free form: it must allocate nothing"
        << (a.news == 0 ? " (malloc without operator new: most likely an Eigen VecX/MatX temporary)"
                        : "");
  return out.str();
}

// Every shipped model, so that standard DH, modified DH, prismatic joints and a two-link arm all
// take their turn through the code paths.
const char* const model_names[] = {"puma560", "puma560akb", "stanford", "twolink"};

}  // namespace

TEST_CASE("the allocation counters see allocations (the zero checks below are not vacuous)",
          "[no_allocation]") {
  const Model& puma = test::model("puma560");
  // Writing XML builds std::strings inside lib: operator new (another translation unit, so the
  // compiler cannot elide the allocations).
  const Allocations strings = allocations_of([&] { (void)robot_to_xml(puma.robot()); }, 3);
  INFO("robot_to_xml: " << strings.news << " operator new call(s)");
  CHECK(strings.news > 0);
#if DYNLAB_TEST_COUNT_MALLOC
  // The convenience form returns a VecX, allocated by Eigen with malloc inside lib.
  const VecX q = test::random_q(puma, 1), z = VecX::Zero(puma.n());
  const Allocations vectors = allocations_of([&] { (void)rne(puma, q, z, z); }, 10);
  INFO("rne's convenience form: " << vectors.mallocs << " malloc call(s) in 10 calls");
  CHECK(vectors.mallocs >= 10);
#else
  WARN(
      "built with a sanitizer: malloc is not counted, only operator new (Eigen's VecX/MatX "
      "allocations go unseen)");
#endif
}

TEST_CASE("rne(model, q, qd, qdd, options, data) makes no heap allocation", "[no_allocation]") {
  for (const char* name : model_names) {
    const Model& m = test::model(name);
    const VecX q = test::random_q(m, 7);
    const VecX qd = test::random_vector(m.n(), 1.0, 8);
    const VecX qdd = test::random_vector(m.n(), 2.0, 9);
    NewtonEulerData data;

    RneOptions full;  // the toolbox's defaults: motor inertia and friction on
    full.fext << 1, -2, 3, 0.1, -0.2, 0.3;
    RneOptions rigid;
    rigid.motor_inertia = false;
    rigid.friction = false;
    rigid.gravity = Vec3(0, 0, 9.81);

    const Allocations a_full = allocations_of([&] { rne(m, q, qd, qdd, full, data); });
    INFO(describe("rne (motor inertia, friction, fext)", name, a_full));
    CHECK(a_full.none());
    const Allocations a_rigid = allocations_of([&] { rne(m, q, qd, qdd, rigid, data); });
    INFO(describe("rne (rigid body, explicit gravity)", name, a_rigid));
    CHECK(a_rigid.none());
  }
}

TEST_CASE("inertia(model, q, options, crba_data) makes no heap allocation", "[no_allocation]") {
  for (const char* name : model_names) {
    const Model& m = test::model(name);
    const VecX q = test::random_q(m, 11);
    CrbaData crba;
    for (const bool motor : {true, false}) {
      InertiaOptions options;
      options.motor_inertia = motor;
      const Allocations a = allocations_of([&] { inertia(m, q, options, crba); });
      INFO(describe(motor ? "inertia (with motor inertia)" : "inertia (rigid body)", name, a));
      CHECK(a.none());
    }
  }
}

TEST_CASE("gravload(model, q, G) makes no heap allocation", "[no_allocation]") {
  for (const char* name : model_names) {
    const Model& m = test::model(name);
    const VecX q = test::random_q(m, 12);
    JointVec G;
    const Allocations a = allocations_of([&] { gravload(m, q, G); });
    INFO(describe("gravload (the robot's gravity)", name, a));
    CHECK(a.none());
    const Vec3 g(0.5, 0, -9.81);
    const Allocations b = allocations_of([&] { gravload(m, q, G, g); });
    INFO(describe("gravload (explicit gravity)", name, b));
    CHECK(b.none());
  }
}

TEST_CASE("jacob0(model, q, J) and jacobe(model, q, J) make no heap allocation",
          "[no_allocation]") {
  for (const char* name : model_names) {
    const Model& m = test::model(name);
    const VecX q = test::random_q(m, 13);
    JointJacobian J;
    const Allocations a0 = allocations_of([&] { jacob0(m, q, J); });
    INFO(describe("jacob0", name, a0));
    CHECK(a0.none());
    const Allocations ae = allocations_of([&] { jacobe(m, q, J); });
    INFO(describe("jacobe", name, ae));
    CHECK(ae.none());
  }
}

TEST_CASE("coriolis(model, q, qd, C) makes no heap allocation", "[no_allocation]") {
  for (const char* name : model_names) {
    const Model& m = test::model(name);
    const VecX q = test::random_q(m, 14);
    const VecX qd = test::random_vector(m.n(), 1.0, 15);
    JointMat C;
    const Allocations a = allocations_of([&] { coriolis(m, q, qd, C); });
    INFO(describe("coriolis", name, a));
    CHECK(a.none());
  }
}
