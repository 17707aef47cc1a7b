#include "apps/fe_handover.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>
#include <vector>

namespace pkm::apps {

int hand_over_to_fe_program(int argc, char** argv) {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) {
    std::cerr << "pkmfem: internal error: cannot find the running program (/proc/self/exe): " << ec.message() << '\n';
    return 3;
  }
  const std::string fe = (self.parent_path() / "pkmfem-fe").string();
  std::vector<char*> args{const_cast<char*>(fe.c_str())};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);
  ::execv(fe.c_str(), args.data());
  std::cerr << "pkmfem: internal error: cannot run " << fe << " for the command " << argv[1] << ": "
            << std::strerror(errno) << '\n';
  return 3;
}

}  // namespace pkm::apps
