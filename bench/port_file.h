// WaitForPortFile: the benchmarks' way to learn the port of a server they
// started as a child process (`--port_file` of ss2d-brain, the fake brain of
// ss2d_proxy_bench): polls `path` up to `tries` times, `interval` apart, for a
// positive port number, removes the file when it has one and returns the
// port; 0 when none came. Header-only; bench/ use only.
#ifndef SS2D_BENCH_PORT_FILE_H_
#define SS2D_BENCH_PORT_FILE_H_

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace ss2d::bench {

inline int WaitForPortFile(const std::string& path, int tries, std::chrono::milliseconds interval) {
  for (int i = 0; i < tries; ++i) {
    std::ifstream in(path);
    int port = 0;
    if (in >> port && port > 0) {
      std::filesystem::remove(path);
      return port;
    }
    std::this_thread::sleep_for(interval);
  }
  return 0;
}

}  // namespace ss2d::bench

#endif  // SS2D_BENCH_PORT_FILE_H_
