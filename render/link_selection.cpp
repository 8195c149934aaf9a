#include "render/link_selection.h"

#include <algorithm>

namespace swarm3d::render {

const std::vector<size_t>& LinkSelection::Select(const engine::Snapshot& snapshot, size_t all_up_to,
                                                 size_t per_vehicle, size_t cap) {
  const size_t n = snapshot.vehicles.size();
  links_.clear();
  for (size_t k = 0; k < snapshot.links.size(); ++k) {
    const auto [i, j] = snapshot.links[k];
    if (i >= n || j >= n) continue;
    const engine::Vec3 d =
        snapshot.vehicles[i].pose.position_m - snapshot.vehicles[j].pose.position_m;
    links_.emplace_back(engine::SquaredNorm(d), k);
  }
  drawn_.clear();
  if (links_.size() <= all_up_to) {
    for (const auto& link : links_) drawn_.push_back(link.second);
    return drawn_;
  }
  // each vehicle's links, by counting sort on their ends
  start_.assign(n + 1, 0);
  for (const auto& link : links_) {
    const auto [i, j] = snapshot.links[link.second];
    ++start_[i + 1];
    ++start_[j + 1];
  }
  for (size_t v = 0; v < n; ++v) start_[v + 1] += start_[v];
  fill_.assign(start_.begin(), start_.end() - 1);
  ends_.resize(start_[n]);
  for (const auto& link : links_) {
    const auto [i, j] = snapshot.links[link.second];
    ends_[fill_[i]++] = link;
    ends_[fill_[j]++] = link;
  }
  // a link stays when it is one of the per_vehicle shortest of either end
  keep_.assign(snapshot.links.size(), 0);
  for (size_t v = 0; v < n; ++v) {
    const auto begin = ends_.begin() + start_[v], end = ends_.begin() + start_[v + 1];
    const auto last = end - begin > static_cast<std::ptrdiff_t>(per_vehicle)
                          ? begin + static_cast<std::ptrdiff_t>(per_vehicle)
                          : end;
    std::nth_element(begin, last, end);
    for (auto it = begin; it != last; ++it) keep_[it->second] = 1;
  }
  std::erase_if(links_, [&](const auto& link) { return keep_[link.second] == 0; });
  if (links_.size() > cap) {
    std::nth_element(links_.begin(), links_.begin() + static_cast<std::ptrdiff_t>(cap),
                     links_.end());
    links_.resize(cap);
  }
  for (const auto& link : links_) drawn_.push_back(link.second);
  std::sort(drawn_.begin(), drawn_.end());
  return drawn_;
}

}  // namespace swarm3d::render
