#include "decel/mc/metric_sink.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace decel::mc {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
bool Extremum(const MetricDef& d) {
  return d.kind == MetricKind::kPeak || d.kind == MetricKind::kMinimum;
}
bool IsLongitude(const std::string& q) { return q.ends_with("longitude_deg"); }
}  // namespace

std::string ColumnUnit(const std::string& column) {
  static const char* kSuffixes[] = {"_W_m2", "_N_m", "_m_s2", "_m_s", "_deg_s", "_kg_m3", "_m",
                                    "_deg",  "_Pa",  "_K",    "_N",   "_kg",    "_s"};
  for (const char* s : kSuffixes) {
    const std::string suf(s);
    if (column.size() > suf.size() &&
        column.compare(column.size() - suf.size(), suf.size(), suf) == 0) {
      return suf.substr(1);
    }
  }
  return "";
}

MetricSink::MetricSink(const std::vector<MetricDef>& defs) : defs_(defs) {}

void MetricSink::Reset() {
  const size_t n = defs_.size();
  acc_.assign(n, kNaN);
  window_.assign(n, Window::kOpen);
  close_at_.assign(n, kNaN);
  pending_.assign(n, 0);
  seen_.assign(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (Extremum(defs_[i]) && !defs_[i].from.empty()) window_[i] = Window::kBefore;
    // At a time after the start: the instant is known now (after an event: when it fires).
    if (defs_[i].kind == MetricKind::kAtTime && defs_[i].event.empty())
      close_at_[i] = defs_[i].time;
  }
  have_last_ = false;
  skip_next_ = false;
}

void MetricSink::Begin(const std::vector<std::string>& columns) {
  col_.assign(defs_.size(), -1);
  error_.clear();
  last_.assign(columns.size() + 1, kNaN);
  for (size_t i = 0; i < defs_.size(); ++i) {
    const MetricDef& d = defs_[i];
    if (d.quantity.empty() || d.kind == MetricKind::kRunMetric) continue;
    auto it = std::find(columns.begin(), columns.end(), d.quantity);
    if (it == columns.end()) {
      error_ = "no history column '" + d.quantity + "'";
      continue;
    }
    col_[i] = it - columns.begin();
  }
}

// Adds row v to metric i (a peak, a minimum, or the value at an event).
void MetricSink::Take(size_t i, const double* v) {
  if (col_[i] < 0) return;
  const double x = v[col_[i]];
  double& a = acc_[i];
  switch (defs_[i].kind) {
    case MetricKind::kPeak:
      if (!std::isnan(x) && (std::isnan(a) || x > a)) a = x;
      break;
    case MetricKind::kMinimum:
      if (!std::isnan(x) && (std::isnan(a) || x < a)) a = x;
      break;
    case MetricKind::kAtEvent:
    case MetricKind::kFinal:
      a = x;
      break;
    default:
      break;
  }
}

// Metric i (kAtTime, instant close_at_[i]) from the row v at or after that instant and the
// last row before it.
void MetricSink::TakeAtTime(size_t i, const double* v) {
  seen_[i] = 1;
  if (col_[i] < 0) return;
  const double target = close_at_[i], t = v[0];
  const long c = col_[i];
  if (t == target) {
    acc_[i] = v[c];
  } else if (have_last_ && last_[0] < target) {
    const double x0 = last_[static_cast<size_t>(c)];
    double x1 = v[c];
    if (IsLongitude(defs_[i].quantity)) {  // the short way across ±180°
      if (x1 - x0 > 180.0) x1 -= 360.0;
      if (x1 - x0 < -180.0) x1 += 360.0;
    }
    const double s = (target - last_[0]) / (t - last_[0]);
    double x = x0 + s * (x1 - x0);
    if (IsLongitude(defs_[i].quantity)) {
      if (x > 180.0) x -= 360.0;
      if (x <= -180.0) x += 360.0;
    }
    acc_[i] = x;
  }
  // else the instant lies before the first row: undefined (NaN).
}

void MetricSink::Row(const double* v, size_t n) {
  const double t = v[0];
  if (skip_next_) {
    skip_next_ = false;
    std::copy(v, v + std::min(n, last_.size()), last_.begin());
    have_last_ = true;
    return;
  }
  for (size_t i = 0; i < defs_.size(); ++i) {
    const MetricDef& d = defs_[i];
    if (Extremum(d)) {
      if (window_[i] == Window::kOpen || window_[i] == Window::kClosing) Take(i, v);
      if (window_[i] == Window::kClosing && t >= close_at_[i]) window_[i] = Window::kClosed;
    } else if (d.kind == MetricKind::kFinal) {
      Take(i, v);
    } else if (d.kind == MetricKind::kAtEvent && pending_[i]) {
      Take(i, v);
      pending_[i] = 0;
    } else if (d.kind == MetricKind::kAtTime && !seen_[i] && t >= close_at_[i]) {
      TakeAtTime(i, v);
    }
  }
  std::copy(v, v + std::min(n, last_.size()), last_.begin());
  have_last_ = true;
}

std::vector<double> MetricSink::SaveState(size_t i) const {
  return {acc_[i], static_cast<double>(window_[i]), close_at_[i], static_cast<double>(pending_[i]),
          static_cast<double>(seen_[i])};
}

void MetricSink::RestoreState(size_t i, const std::vector<double>& s) {
  if (s.size() != kStateSize) return;
  acc_[i] = s[0];
  window_[i] = static_cast<Window>(static_cast<int>(s[1]));
  close_at_[i] = s[2];
  pending_[i] = static_cast<char>(s[3] != 0);
  seen_[i] = static_cast<char>(s[4] != 0);
}

void MetricSink::Event(const std::string& name, double t) {
  // The row of this event: the last one if it is at t (no second row follows), else the next.
  const bool on_last = have_last_ && last_[0] == t;
  for (size_t i = 0; i < defs_.size(); ++i) {
    const MetricDef& d = defs_[i];
    if (d.kind == MetricKind::kAtTime && d.event == name && std::isnan(close_at_[i])) {
      close_at_[i] = t + d.time;
      // A zero delay on a row already written at t: that row (before the event's actions).
      if (on_last && d.time == 0.0) TakeAtTime(i, last_.data());
      continue;
    }
    if (d.kind == MetricKind::kAtEvent && d.event == name && !seen_[i]) {
      seen_[i] = 1;
      if (on_last)
        Take(i, last_.data());
      else
        pending_[i] = 1;
    }
    if (!Extremum(d)) continue;
    Window& w = window_[i];
    if (!d.from.empty() && d.from == name) {
      // Opens with the row at t; a `to` that fired earlier at the same instant keeps only it.
      const bool to_same_instant = w == Window::kClosed && close_at_[i] == t;
      if (w == Window::kBefore || to_same_instant) {
        if (on_last) Take(i, last_.data());
        w = to_same_instant ? (on_last ? Window::kClosed : Window::kClosing) : Window::kOpen;
      }
    }
    if (!d.to.empty() && d.to == name && std::isnan(close_at_[i])) {
      close_at_[i] = t;
      if (w == Window::kBefore)
        w = Window::kClosed;  // `to` before `from`: an empty window
      else if (w == Window::kOpen)
        w = on_last ? Window::kClosed : Window::kClosing;
    }
  }
}

std::vector<double> MetricSink::Values(const sim::RunResult& r) const {
  auto event_time = [&](const std::string& name) {
    for (const auto& e : r.events) {
      if (e.name == name) return e.time;
    }
    return kNaN;
  };
  std::vector<double> out(defs_.size(), kNaN);
  for (size_t i = 0; i < defs_.size(); ++i) {
    const MetricDef& d = defs_[i];
    switch (d.kind) {
      case MetricKind::kEventTime:
        out[i] = event_time(d.event);
        break;
      case MetricKind::kTimeBetween:
        out[i] = event_time(d.event_to) - event_time(d.event);
        break;
      case MetricKind::kRunMetric:
        for (const auto& m : r.metrics) {
          if (m.name == d.quantity) out[i] = m.value;
        }
        break;
      default:
        out[i] = acc_[i];
        break;
    }
  }
  return out;
}

}  // namespace decel::mc
