// The process group a run is spread over: MPI_COMM_WORLD when bedlab is built with MPI
// (BEDLAB_MPI) and started by mpirun, else one process. Every call is collective over the group
// unless it says otherwise; with one process each is a no-op (or a copy). core/ reaches MPI only
// through this header, so a build without MPI compiles the same code.
#pragma once
#include <array>
#include <cstddef>
#include <vector>

namespace bedlab::parallel {

bool compiled_with_mpi();
// Starts MPI when the process was launched by an MPI launcher (mpirun/mpiexec set
// OMPI_COMM_WORLD_SIZE or PMI_SIZE); otherwise nothing, and the group is this process alone.
void init(int* argc, char*** argv);
void finalize();
bool active();  // MPI was started (then size() may still be 1)

int rank();
int size();
inline bool is_root() { return rank() == 0; }

void barrier();
void allreduce_sum(double* v, std::size_t n);  // every rank gets the same bits
void allreduce_sum(long long* v, std::size_t n);
double allreduce_max(double v);
// The largest v over the group and the lowest rank holding it.
void allreduce_max_loc(double& v, int& owner);
void broadcast(double* v, std::size_t n, int root);
void broadcast(long long* v, std::size_t n, int root);
// Root receives every rank's `mine` concatenated in rank order (counts per rank in `counts`);
// other ranks get an empty `all`.
void gather_to_root(const std::vector<double>& mine, std::vector<double>& all, std::vector<long long>& counts);
// Exchange with two partners at once: send `sbytes` to `dest`, receive `rbytes` from `src` (-1: no
// partner on that side).
void sendrecv(const void* sbuf, std::size_t sbytes, int dest, void* rbuf, std::size_t rbytes, int src, int tag);

// Non-blocking sends and receives, started one by one and completed together by wait() (which
// the destructor also calls). Buffers must stay put until then.
class Exchange {
 public:
  Exchange();
  ~Exchange();
  Exchange(const Exchange&) = delete;
  Exchange& operator=(const Exchange&) = delete;
  void send(const void* buf, std::size_t bytes, int dest, int tag);
  void receive(void* buf, std::size_t bytes, int src, int tag);
  // v[0..n) become the largest over the group, element by element (collective: every rank starts
  // it in the same order among its collectives), completed with the messages.
  void reduce_max(double* v, int n = 1);
  void wait();
  bool pending() const;

 private:
  struct Impl;
  Impl* impl_;
};

// A Cartesian grid of dims[0] x dims[1] x dims[2] ranks (row-major, x slowest as MPI_Cart_create
// orders it): this rank's coordinates and its neighbours on each side of each axis (-1: none).
struct CartGrid {
  std::array<int, 3> dims{1, 1, 1};
  std::array<int, 3> coords{0, 0, 0};
  std::array<std::array<int, 2>, 3> neighbour{{{-1, -1}, {-1, -1}, {-1, -1}}};
};
int rank_of(const std::array<int, 3>& dims, const std::array<int, 3>& coords);
CartGrid cart_grid(const std::array<int, 3>& dims, const std::array<bool, 3>& periodic);

// Rank grid asked for on the command line (bedlab-cli --mpi-grid PXxPYxPZ); zeros: automatic.
void set_requested_grid(const std::array<int, 3>& g);
std::array<int, 3> requested_grid();

}  // namespace bedlab::parallel
