// murk-health ADDRESS: exits 0 when the murk server at ADDRESS answers the
// standard gRPC health check with SERVING (the container's health check).
//   murk-health [--timeout S] [--tls-ca CA.pem] HOST:PORT

#include <fstream>
#include <iostream>
#include <sstream>

#include "murk/client/service/service_client.h"

int main(int argc, char** argv) {
  murk::client::ClientOptions o;
  o.deadline_s = 3.0;
  o.retries = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--timeout" && i + 1 < argc) {
      o.deadline_s = std::stod(argv[++i]);
    } else if (a == "--tls-ca" && i + 1 < argc) {
      std::ifstream in(argv[++i]);
      std::stringstream s;
      s << in.rdbuf();
      o.root_ca_pem = s.str();
    } else if (a == "--help" || a == "-h") {
      std::cout << "usage: murk-health [--timeout S] [--tls-ca CA.pem] HOST:PORT\n";
      return 0;
    } else {
      o.address = a;
    }
  }
  const bool ok = murk::client::ServiceClient(o).healthy();
  std::cout << o.address << (ok ? " SERVING\n" : " not serving\n");
  return ok ? 0 : 1;
}
