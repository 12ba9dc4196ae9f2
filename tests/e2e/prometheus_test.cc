// A real Prometheus server scraping a real ss2d-brain's /metrics.
//
// The test starts ss2d-brain (--metrics_listen on 127.0.0.1) and Debian's
// `prometheus` binary (own config, scrape every second, TSDB in a temp dir,
// web API on 127.0.0.1), feeds the brain the decisions of a recorded match
// (the fake rcssserver replays a real transcript to a real ss2d-agent), then
// asks Prometheus's HTTP API for ss2d_decisions_total and for
// histogram_quantile over ss2d_decision_stage_seconds_bucket and checks them
// against the brain's own /metrics text and the agent's own count. Both
// processes are stopped by their pid.
//
// Without the prometheus binary (PATH, /usr/bin/prometheus or
// $SS2D_PROMETHEUS) the test is skipped with a message saying so.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gtest/gtest.h"
#include "tests/e2e/child_process.h"
#include "tests/e2e/fake_rcssserver.h"

namespace ss2d::e2e {
namespace {

const std::string kData = SS2D_TEST_DATA_DIR;
const std::string kBin = SS2D_BIN_DIR;

// The prometheus executable, or "" when none is installed.
std::string FindPrometheus() {
  std::vector<std::string> candidates;
  if (const char* env = std::getenv("SS2D_PROMETHEUS"); env != nullptr && *env != '\0') {
    candidates.push_back(env);
  }
  if (const char* path = std::getenv("PATH"); path != nullptr) {
    std::stringstream dirs(path);
    std::string dir;
    while (std::getline(dirs, dir, ':')) {
      if (!dir.empty()) candidates.push_back(dir + "/prometheus");
    }
  }
  candidates.push_back("/usr/bin/prometheus");
  for (const std::string& c : candidates) {
    if (access(c.c_str(), X_OK) == 0) return c;
  }
  return "";
}

// A port on 127.0.0.1 that was free a moment ago (bind to 0, then close).
int FreeLocalPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  socklen_t len = sizeof(addr);
  int port = -1;
  if (bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0 &&
      getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len) == 0) {
    port = ntohs(addr.sin_port);
  }
  close(fd);
  return port;
}

struct HttpResponse {
  int status = 0;  // 0: no connection / no answer
  std::string body;
};

// GET http://127.0.0.1:port/target with HTTP/1.0 (the server closes).
HttpResponse HttpGet(int port, const std::string& target) {
  HttpResponse response;
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return response;
  timeval timeout{5, 0};
  setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof(timeout));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = htons(static_cast<uint16_t>(port));
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) {
    close(fd);
    return response;
  }
  const std::string request = "GET " + target + " HTTP/1.0\r\nHost: 127.0.0.1\r\n\r\n";
  if (send(fd, request.data(), request.size(), MSG_NOSIGNAL) !=
      static_cast<ssize_t>(request.size())) {
    close(fd);
    return response;
  }
  std::string raw;
  char buffer[8192];
  while (true) {
    const ssize_t n = recv(fd, buffer, sizeof(buffer), 0);
    if (n <= 0) break;
    raw.append(buffer, static_cast<size_t>(n));
  }
  close(fd);
  const size_t header_end = raw.find("\r\n\r\n");
  if (raw.rfind("HTTP/1.", 0) != 0 || header_end == std::string::npos) return response;
  response.status = std::atoi(raw.c_str() + raw.find(' ') + 1);
  response.body = raw.substr(header_end + 4);
  return response;
}

std::string UrlEncoded(const std::string& text) {
  std::string out;
  for (const unsigned char c : text) {
    if (std::isalnum(c) != 0 || c == '-' || c == '_' || c == '.' || c == '~') {
      out += static_cast<char>(c);
    } else {
      char hex[4];
      std::snprintf(hex, sizeof(hex), "%%%02X", c);
      out += hex;
    }
  }
  return out;
}

// The sample values of an instant query's vector result, in answer order;
// nullopt when the query failed. "NaN" and "+Inf" parse as such.
std::optional<std::vector<double>> PromQuery(int port, const std::string& query,
                                             std::string* body_out = nullptr) {
  const HttpResponse r = HttpGet(port, "/api/v1/query?query=" + UrlEncoded(query));
  if (body_out != nullptr) *body_out = r.body;
  if (r.status != 200 || r.body.find("\"status\":\"success\"") == std::string::npos) {
    return std::nullopt;
  }
  std::vector<double> values;
  const std::regex sample("\"value\":\\[[-0-9.e+]+,\"([^\"]+)\"\\]");
  for (auto it = std::sregex_iterator(r.body.begin(), r.body.end(), sample);
       it != std::sregex_iterator(); ++it) {
    values.push_back(std::strtod((*it)[1].str().c_str(), nullptr));
  }
  return values;
}

// The brain's own numbers, read from its /metrics text.
struct BrainCounts {
  double decisions = 0;  // sum of ss2d_decisions_total over all series
  // Per stage: upper bound -> cumulative count, summed over series.
  std::map<std::string, std::map<double, double>> buckets;
  std::map<std::string, double> counts;  // per stage: _count summed
};

BrainCounts ParseBrainMetrics(const std::string& text) {
  BrainCounts counts;
  const std::regex bucket(
      "^ss2d_decision_stage_seconds_bucket\\{.*stage=\"([a-z_]+)\",le=\"([^\"]+)\"\\} (\\S+)$");
  const std::regex count("^ss2d_decision_stage_seconds_count\\{.*stage=\"([a-z_]+)\"\\} (\\S+)$");
  const std::regex decisions("^ss2d_decisions_total\\{.*\\} (\\S+)$");
  std::stringstream lines(text);
  std::string line;
  std::smatch m;
  while (std::getline(lines, line)) {
    if (std::regex_match(line, m, bucket)) {
      const double le = m[2] == "+Inf" ? std::numeric_limits<double>::infinity()
                                       : std::strtod(m[2].str().c_str(), nullptr);
      counts.buckets[m[1]][le] += std::strtod(m[3].str().c_str(), nullptr);
    } else if (std::regex_match(line, m, count)) {
      counts.counts[m[1]] += std::strtod(m[2].str().c_str(), nullptr);
    } else if (std::regex_match(line, m, decisions)) {
      counts.decisions += std::strtod(m[1].str().c_str(), nullptr);
    }
  }
  return counts;
}

// The q-quantile of cumulative buckets as Prometheus defines
// histogram_quantile: the first bucket whose count reaches q * total,
// linear interpolation inside it (lower bound 0 for the first bucket); a
// rank in the +Inf bucket answers the highest finite bound.
double ExpectedQuantile(double q, const std::map<double, double>& cumulative) {
  const double total = cumulative.rbegin()->second;
  const double rank = q * total;
  double lower = 0, below = 0;
  for (const auto& [le, count] : cumulative) {
    if (count >= rank) {
      if (std::isinf(le)) return lower;
      if (count == below) return le;
      return lower + (le - lower) * (rank - below) / (count - below);
    }
    lower = le;
    below = count;
  }
  return lower;
}

long StatValue(const std::string& json, const std::string& key) {
  const std::regex pattern("\"" + key + "\": ([0-9]+)");
  std::smatch match;
  if (!std::regex_search(json, match, pattern)) return -1;
  return std::atol(match[1].str().c_str());
}

class PrometheusScrapeTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = MakeTempDir("ss2d_prometheus_"); }
  void TearDown() override {
    // Stop both by pid (the ChildProcess destructors SIGKILL what is left).
    for (std::unique_ptr<ChildProcess>* p : {&prometheus_, &brain_}) {
      if (*p != nullptr && (*p)->running()) {
        (*p)->Signal(SIGTERM);
        (*p)->WaitFor(10000);
      }
    }
    prometheus_.reset();
    brain_.reset();
    if (!HasFailure()) {
      std::error_code ignored;
      std::filesystem::remove_all(dir_, ignored);
    } else {
      std::printf("prometheus test files kept in %s\n", dir_.c_str());
    }
  }
  std::string dir_;
  std::unique_ptr<ChildProcess> brain_;
  std::unique_ptr<ChildProcess> prometheus_;
};

TEST_F(PrometheusScrapeTest, PrometheusScrapesDecisionCountsAndStageHistograms) {
  const std::string prometheus_bin = FindPrometheus();
  if (prometheus_bin.empty()) {
    GTEST_SKIP() << "prometheus binary not found (install the Debian package `prometheus`, "
                    "or set SS2D_PROMETHEUS): test skipped";
  }
  const int metrics_port = FreeLocalPort();
  const int prometheus_port = FreeLocalPort();
  ASSERT_GT(metrics_port, 0);
  ASSERT_GT(prometheus_port, 0);
  ASSERT_NE(metrics_port, prometheus_port);

  int brain_port = 0;
  auto brain =
      StartBrain(dir_, &brain_port, {"--metrics_listen=127.0.0.1:" + std::to_string(metrics_port)});
  ASSERT_TRUE(brain.ok()) << brain.status();
  brain_ = std::move(*brain);

  {
    std::ofstream config(dir_ + "/prometheus.yml");
    config << "global:\n"
              "  scrape_interval: 1s\n"
              "  scrape_timeout: 1s\n"
              "  evaluation_interval: 1s\n"
              "scrape_configs:\n"
              "  - job_name: ss2d-brain\n"
              "    static_configs:\n"
              "      - targets: ['127.0.0.1:"
           << metrics_port << "']\n";
  }
  auto prometheus =
      ChildProcess::Spawn({prometheus_bin, "--config.file=" + dir_ + "/prometheus.yml",
                           "--storage.tsdb.path=" + dir_ + "/tsdb",
                           "--web.listen-address=127.0.0.1:" + std::to_string(prometheus_port)},
                          dir_ + "/prometheus.out", dir_ + "/prometheus.err");
  ASSERT_TRUE(prometheus.ok()) << prometheus.status();
  prometheus_ = std::move(*prometheus);
  bool ready = false;
  for (int i = 0; i < 300 && !ready; ++i) {
    ready = HttpGet(prometheus_port, "/-/ready").status == 200;
    if (!ready) {
      ASSERT_TRUE(prometheus_->running()) << ReadFile(dir_ + "/prometheus.err");
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  ASSERT_TRUE(ready) << "prometheus not ready after 30 s:\n" << ReadFile(dir_ + "/prometheus.err");

  // A recorded match's observations, through a real proxy, to the brain.
  auto transcript = LoadTranscript(kData + "/player_v18_vs_helios.txt");
  ASSERT_TRUE(transcript.ok()) << transcript.status();
  const long thinks =
      std::count(transcript->datagrams.begin(), transcript->datagrams.end(), "(think)");
  ASSERT_GT(thinks, 50);
  FakeServerOptions options;
  options.synch = true;
  auto server = FakeRcssserver::Start(*transcript, options);
  ASSERT_TRUE(server.ok()) << server.status();
  auto agent = ChildProcess::Spawn(
      {kBin + "/ss2d-agent", "--host=127.0.0.1", "--port=" + std::to_string((*server)->port()),
       "--team=PROM", "--brain=127.0.0.1:" + std::to_string(brain_port), "--match_id=prom1",
       "--stats_file=" + dir_ + "/agent_stats.json", "--decision_deadline_ms=200"},
      dir_ + "/agent.out", dir_ + "/agent.err");
  ASSERT_TRUE(agent.ok()) << agent.status();
  (*server)->Wait();
  ASSERT_TRUE((*agent)->WaitFor(10000).has_value()) << ReadFile(dir_ + "/agent.err");
  const std::string stats = ReadFile(dir_ + "/agent_stats.json");
  const long brain_decisions_seen_by_agent = StatValue(stats, "brain_decisions");
  ASSERT_GT(brain_decisions_seen_by_agent, thinks * 9 / 10) << stats;

  // The brain's own view, straight from its endpoint.
  const HttpResponse own = HttpGet(metrics_port, "/metrics");
  ASSERT_EQ(own.status, 200);
  const BrainCounts brain_counts = ParseBrainMetrics(own.body);
  // Every think was one request; the brain answered each (the agent may
  // have counted a late answer as a fallback).
  EXPECT_GE(brain_counts.decisions, static_cast<double>(brain_decisions_seen_by_agent));
  EXPECT_LE(brain_counts.decisions, static_cast<double>(thinks));
  ASSERT_EQ(brain_counts.buckets.count("decide"), 1u) << own.body.substr(0, 2000);
  ASSERT_EQ(brain_counts.buckets.count("total"), 1u);

  // Prometheus: wait until a scrape after the replay holds the final count.
  std::optional<std::vector<double>> scraped;
  std::string body;
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < until) {
    scraped = PromQuery(prometheus_port, "sum(ss2d_decisions_total)", &body);
    if (scraped && scraped->size() == 1 && (*scraped)[0] == brain_counts.decisions) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  ASSERT_TRUE(scraped.has_value()) << body;
  ASSERT_EQ(scraped->size(), 1u) << body;
  EXPECT_EQ((*scraped)[0], brain_counts.decisions) << body;

  // The target is up and the series carry the session's labels.
  const auto up = PromQuery(prometheus_port, "up{job=\"ss2d-brain\"}", &body);
  ASSERT_TRUE(up.has_value()) << body;
  ASSERT_EQ(up->size(), 1u) << body;
  EXPECT_EQ((*up)[0], 1.0);
  const auto labelled = PromQuery(
      prometheus_port, "ss2d_decisions_total{match=\"prom1\",team=\"PROM\",strategy!=\"\"}", &body);
  ASSERT_TRUE(labelled.has_value()) << body;
  ASSERT_EQ(labelled->size(), 1u) << body;
  EXPECT_EQ((*labelled)[0], brain_counts.decisions);

  // Stage histograms: counts and quantiles as the brain's own buckets give.
  for (const std::string stage : {"decide", "total", "world_update"}) {
    SCOPED_TRACE("stage " + stage);
    const auto count = PromQuery(
        prometheus_port, "sum(ss2d_decision_stage_seconds_count{stage=\"" + stage + "\"})", &body);
    ASSERT_TRUE(count.has_value() && count->size() == 1u) << body;
    EXPECT_EQ((*count)[0], brain_counts.counts.at(stage));
    EXPECT_EQ((*count)[0], brain_counts.decisions);
    for (const double q : {0.5, 0.99}) {
      const auto value = PromQuery(
          prometheus_port,
          "histogram_quantile(" + std::to_string(q) +
              ", sum by (le) (ss2d_decision_stage_seconds_bucket{stage=\"" + stage + "\"}))",
          &body);
      ASSERT_TRUE(value.has_value() && value->size() == 1u) << body;
      const double expected = ExpectedQuantile(q, brain_counts.buckets.at(stage));
      EXPECT_GT((*value)[0], 0.0) << body;
      EXPECT_NEAR((*value)[0], expected, 1e-9 + 1e-6 * expected) << "q=" << q << " " << body;
      std::printf("prometheus: %s p%.0f = %.6f s (brain buckets: %.6f s)\n", stage.c_str(), q * 100,
                  (*value)[0], expected);
    }
  }
  // A decision's total includes its decide stage.
  const auto decide99 = PromQuery(prometheus_port,
                                  "histogram_quantile(0.99, sum by (le) "
                                  "(ss2d_decision_stage_seconds_bucket{stage=\"decide\"}))");
  const auto total99 = PromQuery(prometheus_port,
                                 "histogram_quantile(0.99, sum by (le) "
                                 "(ss2d_decision_stage_seconds_bucket{stage=\"total\"}))");
  ASSERT_TRUE(decide99 && total99 && decide99->size() == 1 && total99->size() == 1);
  EXPECT_LE((*decide99)[0], (*total99)[0]);
  std::printf(
      "prometheus: ss2d_decisions_total = %.0f (agent: %ld brain decisions of %ld thinks)\n",
      brain_counts.decisions, brain_decisions_seen_by_agent, thinks);
}

}  // namespace
}  // namespace ss2d::e2e
