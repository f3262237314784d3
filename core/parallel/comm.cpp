// parallel::comm with MPI (BEDLAB_HAVE_MPI) or for one process.
#include "parallel/comm.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#ifdef BEDLAB_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only (no Open MPI C++ bindings to link)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace bedlab::parallel {
namespace {
bool g_active = false;
int g_rank = 0, g_size = 1;
std::array<int, 3> g_requested{0, 0, 0};
}  // namespace

int rank_of(const std::array<int, 3>& d, const std::array<int, 3>& c) { return (c[0] * d[1] + c[1]) * d[2] + c[2]; }

void set_requested_grid(const std::array<int, 3>& g) { g_requested = g; }
std::array<int, 3> requested_grid() { return g_requested; }
bool active() { return g_active; }
int rank() { return g_rank; }
int size() { return g_size; }

#ifdef BEDLAB_HAVE_MPI
bool compiled_with_mpi() { return true; }

void init(int* argc, char*** argv) {
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMI_SIZE") && !std::getenv("PMIX_RANK")) return;
  int provided = 0;
  MPI_Init_thread(argc, argv, MPI_THREAD_FUNNELED, &provided);
  g_active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
}

void finalize() {
  if (!g_active) return;
  int done = 0;
  MPI_Finalized(&done);
  if (!done) MPI_Finalize();
  g_active = false;
}

void barrier() {
  if (g_size > 1) MPI_Barrier(MPI_COMM_WORLD);
}
void allreduce_sum(double* v, std::size_t n) {
  // Reduce then broadcast: every rank gets the same bits (MPI_Allreduce does not promise that).
  if (g_size == 1 || !n) return;
  if (g_rank == 0) MPI_Reduce(MPI_IN_PLACE, v, int(n), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  else MPI_Reduce(v, nullptr, int(n), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  MPI_Bcast(v, int(n), MPI_DOUBLE, 0, MPI_COMM_WORLD);
}
void allreduce_sum(long long* v, std::size_t n) {
  if (g_size > 1 && n) MPI_Allreduce(MPI_IN_PLACE, v, int(n), MPI_LONG_LONG, MPI_SUM, MPI_COMM_WORLD);
}
double allreduce_max(double v) {
  if (g_size > 1) MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return v;
}
void allreduce_max_loc(double& v, int& owner) {
  owner = g_rank;
  if (g_size == 1) return;
  struct {
    double v;
    int r;
  } in{v, g_rank}, out{};
  MPI_Allreduce(&in, &out, 1, MPI_DOUBLE_INT, MPI_MAXLOC, MPI_COMM_WORLD);
  v = out.v;
  owner = out.r;
}
void broadcast(double* v, std::size_t n, int root) {
  if (g_size > 1 && n) MPI_Bcast(v, int(n), MPI_DOUBLE, root, MPI_COMM_WORLD);
}
void broadcast(long long* v, std::size_t n, int root) {
  if (g_size > 1 && n) MPI_Bcast(v, int(n), MPI_LONG_LONG, root, MPI_COMM_WORLD);
}
void gather_to_root(const std::vector<double>& mine, std::vector<double>& all, std::vector<long long>& counts) {
  if (g_size == 1) {
    all = mine;
    counts = {(long long)mine.size()};
    return;
  }
  long long n = (long long)mine.size();
  counts.assign(std::size_t(g_size), 0);
  MPI_Gather(&n, 1, MPI_LONG_LONG, counts.data(), 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD);
  std::vector<int> c(static_cast<std::size_t>(g_size)), d(static_cast<std::size_t>(g_size));
  long long total = 0;
  for (int r = 0; r < g_size; ++r) {
    if (counts[std::size_t(r)] > 0x7fffffffLL || total > 0x7fffffffLL)
      throw std::runtime_error("gather_to_root: more than 2^31 values per rank");
    c[std::size_t(r)] = int(counts[std::size_t(r)]);
    d[std::size_t(r)] = int(total);
    total += counts[std::size_t(r)];
  }
  all.assign(g_rank == 0 ? std::size_t(total) : 0, 0.0);
  MPI_Gatherv(mine.data(), int(n), MPI_DOUBLE, all.data(), c.data(), d.data(), MPI_DOUBLE, 0, MPI_COMM_WORLD);
  if (g_rank != 0) counts.clear();
}
void sendrecv(const void* sbuf, std::size_t sbytes, int dest, void* rbuf, std::size_t rbytes, int src, int tag) {
  if (g_size == 1) {
    if (dest == 0 && src == 0) std::memcpy(rbuf, sbuf, std::min(sbytes, rbytes));
    return;
  }
  MPI_Sendrecv(sbuf, int(sbytes), MPI_BYTE, dest < 0 ? MPI_PROC_NULL : dest, tag, rbuf, int(rbytes), MPI_BYTE,
               src < 0 ? MPI_PROC_NULL : src, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
}
struct Exchange::Impl {
  std::vector<MPI_Request> req;
};
Exchange::Exchange() : impl_(new Impl) {}
Exchange::~Exchange() {
  wait();
  delete impl_;
}
void Exchange::send(const void* buf, std::size_t bytes, int dest, int tag) {
  if (dest < 0 || g_size == 1) return;
  impl_->req.emplace_back();
  MPI_Isend(buf, int(bytes), MPI_BYTE, dest, tag, MPI_COMM_WORLD, &impl_->req.back());
}
void Exchange::receive(void* buf, std::size_t bytes, int src, int tag) {
  if (src < 0 || g_size == 1) return;
  impl_->req.emplace_back();
  MPI_Irecv(buf, int(bytes), MPI_BYTE, src, tag, MPI_COMM_WORLD, &impl_->req.back());
}
void Exchange::reduce_max(double* v, int n) {
  if (g_size == 1) return;
  impl_->req.emplace_back();
  MPI_Iallreduce(MPI_IN_PLACE, v, n, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD, &impl_->req.back());
}
void Exchange::wait() {
  if (impl_->req.empty()) return;
  MPI_Waitall(int(impl_->req.size()), impl_->req.data(), MPI_STATUSES_IGNORE);
  impl_->req.clear();
}
bool Exchange::pending() const { return !impl_->req.empty(); }
#else
struct Exchange::Impl {};
Exchange::Exchange() : impl_(new Impl) {}
Exchange::~Exchange() { delete impl_; }
void Exchange::send(const void*, std::size_t, int, int) {}
void Exchange::receive(void*, std::size_t, int, int) {}
void Exchange::reduce_max(double*, int) {}
void Exchange::wait() {}
bool Exchange::pending() const { return false; }
bool compiled_with_mpi() { return false; }
void init(int*, char***) {}
void finalize() {}
void barrier() {}
void allreduce_sum(double*, std::size_t) {}
void allreduce_sum(long long*, std::size_t) {}
double allreduce_max(double v) { return v; }
void allreduce_max_loc(double&, int& owner) { owner = 0; }
void broadcast(double*, std::size_t, int) {}
void broadcast(long long*, std::size_t, int) {}
void gather_to_root(const std::vector<double>& mine, std::vector<double>& all, std::vector<long long>& counts) {
  all = mine;
  counts = {(long long)mine.size()};
}
void sendrecv(const void* sbuf, std::size_t sbytes, int dest, void* rbuf, std::size_t rbytes, int src, int) {
  if (dest == 0 && src == 0) std::memcpy(rbuf, sbuf, std::min(sbytes, rbytes));
}
#endif

CartGrid cart_grid(const std::array<int, 3>& dims, const std::array<bool, 3>& periodic) {
  if (dims[0] * dims[1] * dims[2] != g_size)
    throw std::invalid_argument("rank grid " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                                std::to_string(dims[2]) + " does not hold " + std::to_string(g_size) + " ranks");
  CartGrid g;
  g.dims = dims;
  int r = g_rank;
  g.coords[2] = r % dims[2];
  r /= dims[2];
  g.coords[1] = r % dims[1];
  g.coords[0] = r / dims[1];
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 2; ++s) {
      std::array<int, 3> c = g.coords;
      c[a] += s == 0 ? -1 : 1;
      if (c[a] < 0 || c[a] >= dims[a]) {
        if (!periodic[a] || dims[a] == 1) continue;
        c[a] = (c[a] + dims[a]) % dims[a];
      }
      g.neighbour[a][s] = rank_of(dims, c);
    }
  return g;
}

}  // namespace bedlab::parallel
