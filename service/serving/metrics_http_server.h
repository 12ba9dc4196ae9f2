// MetricsHttpServer: a tiny HTTP/1.1 server for Prometheus scrapes.
//
// GET /metrics answers 200 with the text `render()` returns (Content-Type
// text/plain; version=0.0.4); GET / lists it; other paths get 404, other
// methods 405, malformed requests 400. One connection at a time on one
// thread (POSIX sockets and poll); each answer closes its connection
// (Connection: close), and a client that is slower than `io_timeout` is
// dropped, so a stuck scraper cannot hold the thread.
//
// Ownership: owns its socket and thread; `render` is called on that thread
// and must stay valid until Stop(). Thread-safe: Stop may be called from any
// thread; it is idempotent and run by the destructor.
#ifndef SS2D_SERVICE_SERVING_METRICS_HTTP_SERVER_H_
#define SS2D_SERVICE_SERVING_METRICS_HTTP_SERVER_H_

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "absl/status/statusor.h"
#include "absl/time/time.h"

namespace ss2d::serving {

class MetricsHttpServer {
 public:
  struct Options {
    // "host:port" or just "port" (then on 127.0.0.1); IPv4 host or
    // "localhost"; port 0 picks a free one.
    std::string listen = "127.0.0.1:9464";
    // The most a request may take to arrive, and its answer to leave.
    absl::Duration io_timeout = absl::Seconds(2);
    // Longer requests (line and headers) get 400.
    size_t max_request_bytes = 8 * 1024;
  };

  static absl::StatusOr<std::unique_ptr<MetricsHttpServer>> Start(
      Options options, std::function<std::string()> render);
  ~MetricsHttpServer();

  MetricsHttpServer(const MetricsHttpServer&) = delete;
  MetricsHttpServer& operator=(const MetricsHttpServer&) = delete;

  int port() const { return port_; }
  void Stop();

 private:
  MetricsHttpServer(Options options, std::function<std::string()> render, int listen_fd,
                    int wake_read, int wake_write, int port);
  void Loop();
  void Serve(int fd);

  const Options options_;
  const std::function<std::string()> render_;
  const int listen_fd_;
  // Stop() writes a byte here to wake the poll loop.
  const int wake_read_;
  const int wake_write_;
  const int port_;
  std::thread thread_;
  std::once_flag stop_once_;
};

}  // namespace ss2d::serving

#endif  // SS2D_SERVICE_SERVING_METRICS_HTTP_SERVER_H_
