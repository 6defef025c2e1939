// duet — open nodes, node selection and plunging (see node_queue.h).
#include "mip/node_queue.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

namespace duet::milp::mip {

void NodeQueue::push(Node&& node) {
  const Key key{node.bound, node.id};
  nodes_.emplace(node.id, std::move(node));
  open_.insert(key);
}

void NodeQueue::parkPlungeChild() {
  if (!next_) return;
  push(std::move(*next_));
  next_.reset();
}

std::set<NodeQueue::Key>::iterator NodeQueue::selectDepthFirst() {
  auto it = open_.begin();
  std::int64_t best_id = -1;
  int best_depth = -1;
  // the most recently created node (largest id) of maximum depth among a few best
  for (auto jt = open_.begin(); jt != open_.end(); ++jt) {
    const Node& nd = nodes_.at(jt->id);
    if (nd.depth > best_depth || (nd.depth == best_depth && jt->id > best_id)) {
      best_depth = nd.depth;
      best_id = jt->id;
      it = jt;
    }
    if (open_.size() > kDepthFirstScanLimit &&
        std::distance(open_.begin(), jt) > static_cast<std::ptrdiff_t>(kDepthFirstScanLimit))
      break;
  }
  return it;
}

Node NodeQueue::take(bool has_incumbent, bool* warm) {
  if (next_) {
    Node node = std::move(*next_);
    next_.reset();
    *warm = true;
    return node;
  }
  // best bound, or depth-first (most recent) before the first incumbent / beyond the memory bound
  const bool depth_first = !has_incumbent || static_cast<std::int64_t>(open_.size()) > opt_.max_open_nodes;
  const auto it = depth_first ? selectDepthFirst() : open_.begin();
  Node node = std::move(nodes_.at(it->id));
  nodes_.erase(it->id);
  open_.erase(it);
  *warm = false;
  plunge_depth_ = 0;
  return node;
}

void NodeQueue::startPlunge(std::vector<Node>& children) {
  next_ = std::move(children[0]);
  push(std::move(children[1]));
}

void NodeQueue::addChildren(std::vector<Node>& children, double cutoff, bool has_incumbent) {
  const double best_open = bestOpenBound();
  const double limit = std::isfinite(cutoff)
                           ? best_open + opt_.plunge_gap_fraction * (cutoff - std::min(best_open, cutoff))
                           : kInf;
  if (plunge_depth_ < opt_.max_plunge_depth && (children[0].bound <= limit || !has_incumbent)) {
    ++plunge_depth_;
    next_ = std::move(children[0]);
    push(std::move(children[1]));
  } else {
    push(std::move(children[0]));
    push(std::move(children[1]));
  }
}

}  // namespace duet::milp::mip
