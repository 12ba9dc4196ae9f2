// ss2d-world-accuracy TRACE_DIR RCG [--json OUT]: scores the world traces
// of one match (--world_trace DIR of ss2d-brain) against its .rcg.
#include <cstdio>
#include <fstream>
#include <string>

#include "tools/rcg_reader.h"
#include "tools/world_accuracy.h"

int main(int argc, char** argv) {
  std::string json_out;
  std::string args[2];
  int n = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json" && i + 1 < argc) {
      json_out = argv[++i];
    } else if (n < 2) {
      args[n++] = a;
    } else {
      n = 3;
    }
  }
  if (n != 2) {
    std::fprintf(stderr, "usage: %s TRACE_DIR RCG [--json OUT]\n", argv[0]);
    return 2;
  }
  absl::StatusOr<ss2d::rcg::Log> log = ss2d::rcg::ReadRcgFile(args[1]);
  if (!log.ok()) {
    std::fprintf(stderr, "%s\n", log.status().ToString().c_str());
    return 1;
  }
  ss2d::accuracy::Accumulator acc(&*log);
  if (absl::Status s = ss2d::accuracy::AddTraceDir(args[0], &acc); !s.ok()) {
    std::fprintf(stderr, "%s\n", s.ToString().c_str());
    return 1;
  }
  const ss2d::accuracy::Report r = acc.Finish();
  std::fputs(ss2d::accuracy::ReportText(r).c_str(), stdout);
  const std::string json = ss2d::accuracy::ReportJson(r);
  std::printf("%s\n", json.c_str());
  if (!json_out.empty()) {
    std::ofstream out(json_out);
    out << json << "\n";
    if (!out) {
      std::fprintf(stderr, "cannot write %s\n", json_out.c_str());
      return 1;
    }
  }
  return 0;
}
