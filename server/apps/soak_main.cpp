// paprsek-soak: many probe clients against one paprsek-server for a fixed
// time, at random connecting, streaming, changing settings and leaving;
// reports frames served, errors and the server's memory.

#include <CLI/CLI.hpp>
#include <iostream>

#include "probe/soak.h"

int main(int argc, char** argv) {
  using namespace paprsek::probe;
  CLI::App app{"paprsek-soak: a time-bounded soak of a paprsek-server"};
  SoakOptions o;
  bool json = false;
  std::string token;
  app.add_option("--host", o.client.host, "Server address")->capture_default_str();
  app.add_option("--port", o.client.port, "Server port")->required();
  app.add_option("--token", token, "Token, if the server asks for one")->envname("PAPRSEK_TOKEN");
  app.add_option("--clients", o.clients, "Clients at once")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  app.add_option("--seconds", o.seconds, "How long to run")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--warm-up", o.warmUpSeconds, "Seconds before the memory baseline")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--seed", o.seed, "Random seed")->capture_default_str();
  app.add_option("--server-pid", o.serverPid, "The server's process id, for its memory");
  app.add_flag("--json", json, "Print the report as JSON");
  try {
    app.parse(argc, argv);
    if (!token.empty()) o.client.token = token;
    o.client.name = "paprsek-soak";
    SoakReport r = runSoak(o);
    std::cout << (json ? r.toJson().dump(2) + "\n" : r.toText());
    return r.errors == 0 ? 0 : 1;
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception& e) {
    std::cerr << "paprsek-soak: " << e.what() << "\n";
    return 1;
  }
}
