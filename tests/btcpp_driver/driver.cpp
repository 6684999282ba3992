// A BehaviorTree.CPP executor whose leaves live in another process, over a line pipe.
//
// What it is for: lockstep tests against BT.CPP releases other than the 4.8.2 that PyPI's
// behaviortreepy bundles. tests/btcpp_versions.py builds this file against one tagged
// BT.CPP (3.x or 4.x) and drives it; every control node is BT.CPP's own, and every leaf
// callback is a question to the Python side, which answers with the leaf's status. The
// protocol (one line each way, names last because they may hold spaces):
//
//   stdin:  "A <id>" stateful action, "S <id>" synchronous action, "C <id>" condition
//           (all before the tree, each answered "OK" or "ERR <msg>");
//           "X <n>" and n bytes of XML: build the tree;
//           "T": one root tick; "Q": exit at once (no halts: ~Tree is not part of a run).
//   stdout: "OK" / "ERR <msg>" after X; during a tick "c|s|r|h <uid> <id> <name>"
//           (condition tick, onStart or sync tick, onRunning, onHalted), answered on
//           stdin with "S", "F" or "R" ("." for h); the tick ends with "E <STATUS>" or
//           "X <msg>" when BT.CPP raised.
#if __has_include(<behaviortree_cpp_v3/bt_factory.h>)
#include <behaviortree_cpp_v3/bt_factory.h>
#define SMTBT_BTCPP_V3 1
using Config = BT::NodeConfiguration;
#else
#include <behaviortree_cpp/bt_factory.h>
using Config = BT::NodeConfig;
#endif

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <unistd.h>

namespace {

std::string one_line(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return s;
}

std::string read_line() {
  std::string line;
  if (!std::getline(std::cin, line)) {
    _exit(3);  // the Python side went away
  }
  return line;
}

BT::NodeStatus ask(char kind, const BT::TreeNode& node, const std::string& id) {
  std::cout << kind << ' ' << node.UID() << ' ' << id << ' ' << one_line(node.name()) << '\n'
            << std::flush;
  const std::string answer = read_line();
  if (answer == "S") return BT::NodeStatus::SUCCESS;
  if (answer == "R") return BT::NodeStatus::RUNNING;
  return BT::NodeStatus::FAILURE;
}

class RemoteAction : public BT::StatefulActionNode {
 public:
  RemoteAction(const std::string& name, const Config& config, std::string id)
      : BT::StatefulActionNode(name, config), id_(std::move(id)) {}
  static BT::PortsList providedPorts() { return {}; }
  BT::NodeStatus onStart() override { return ask('s', *this, id_); }
  BT::NodeStatus onRunning() override { return ask('r', *this, id_); }
  void onHalted() override { ask('h', *this, id_); }

 private:
  std::string id_;
};

const char* status_name(BT::NodeStatus s) {
  switch (s) {
    case BT::NodeStatus::SUCCESS: return "SUCCESS";
    case BT::NodeStatus::FAILURE: return "FAILURE";
    case BT::NodeStatus::RUNNING: return "RUNNING";
    case BT::NodeStatus::IDLE: return "IDLE";
#ifndef SMTBT_BTCPP_V3
    case BT::NodeStatus::SKIPPED: return "SKIPPED";
#endif
  }
  return "UNKNOWN";
}

#ifdef SMTBT_BTCPP_V3
BT::NodeStatus tick_once(BT::Tree& tree) {
  return tree.tickRoot();  // 3.x: one executeTick of the root, no wake-up loop
}
#else
// 4.1.0 on: tickExactlyOnce (tickOnce then loops on a wake-up signal, 2361662d);
// 4.0.x has no tickExactlyOnce, and its tickOnce ticks once.
template <typename T>
auto tick_impl(T& tree, int) -> decltype(tree.tickExactlyOnce()) {
  return tree.tickExactlyOnce();
}
template <typename T>
BT::NodeStatus tick_impl(T& tree, long) {
  return tree.tickOnce();
}
BT::NodeStatus tick_once(BT::Tree& tree) { return tick_impl(tree, 0); }
#endif

}  // namespace

int main() {
  std::ios::sync_with_stdio(false);
  BT::BehaviorTreeFactory factory;
  BT::Tree tree;
  bool built = false;
  for (;;) {
    const std::string line = read_line();
    if (line.empty()) continue;
    const char cmd = line[0];
    const std::string arg = line.size() > 2 ? line.substr(2) : "";
    try {
      if (cmd == 'A') {
        factory.registerBuilder<RemoteAction>(
            arg, [arg](const std::string& name, const Config& config) {
              return std::make_unique<RemoteAction>(name, config, arg);
            });
      } else if (cmd == 'S') {
        factory.registerSimpleAction(arg, [arg](BT::TreeNode& n) { return ask('s', n, arg); });
      } else if (cmd == 'C') {
        factory.registerSimpleCondition(arg,
                                        [arg](BT::TreeNode& n) { return ask('c', n, arg); });
      }
      if (cmd == 'A' || cmd == 'S' || cmd == 'C') {
        std::cout << "OK\n" << std::flush;
      } else if (cmd == 'X') {
        std::string xml(std::stoul(arg), '\0');
        std::cin.read(&xml[0], static_cast<std::streamsize>(xml.size()));
        try {
          tree = factory.createTreeFromText(xml);
          built = true;
          std::cout << "OK\n" << std::flush;
        } catch (const std::exception& e) {
          std::cout << "ERR " << one_line(e.what()) << '\n' << std::flush;
        }
      } else if (cmd == 'T') {
        if (!built) throw std::runtime_error("no tree");
        try {
          const BT::NodeStatus s = tick_once(tree);
          std::cout << "E " << status_name(s) << '\n' << std::flush;
        } catch (const std::exception& e) {
          std::cout << "X " << one_line(e.what()) << '\n' << std::flush;
        }
      } else if (cmd == 'Q') {
        std::cout << std::flush;
        _exit(0);
      } else {
        std::cout << "ERR unknown command " << one_line(line) << '\n' << std::flush;
      }
    } catch (const std::exception& e) {
      std::cout << "ERR " << one_line(e.what()) << '\n' << std::flush;
    }
  }
}
