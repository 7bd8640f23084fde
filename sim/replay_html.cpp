#include "sim/replay_html.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "core/trace_csv.hpp"
#include "sim/svg.hpp"

namespace forager::sim {
namespace {

// Millimetre and hundredth precision keeps a 20-minute page near 3 MB.
double r3(double v) { return std::round(v * 1000) / 1000; }
double r2(double v) { return std::round(v * 100) / 100; }

nlohmann::json data_of(const Recording& rec) {
    nlohmann::json d;
    d["title"] = rec.title;
    if (rec.has_arena) {
        const Arena& a = rec.arena;
        nlohmann::json obstacles = nlohmann::json::array();
        for (const Box& b : a.obstacles) obstacles.push_back({b.center.x, b.center.y, b.half_w, b.half_h});
        d["arena"] = {{"w", a.width},          {"h", a.height},         {"line", a.line_width},
                      {"r", a.corner_radius},  {"outside", a.outside_light},
                      {"hive", {a.hive.center.x, a.hive.center.y, a.hive.half_w, a.hive.half_h}},
                      {"home", a.home_radius}, {"obstacles", obstacles}, {"objr", a.object_radius},
                      {"nobj", a.objects.size()}};
    }
    d["states"] = rec.states;
    nlohmann::json colours = nlohmann::json::array();
    for (const auto& s : rec.states) colours.push_back(state_colour(top_state(s)));
    d["colours"] = colours;
    std::vector<double> t, x, y, h, fl, gl, us, mv;
    std::vector<int> s, held, tc, l, r, g;
    std::vector<std::string> pr;
    for (const Frame& f : rec.frames) {
        t.push_back(r3(f.t));
        x.push_back(r3(f.x));
        y.push_back(r3(f.y));
        h.push_back(r3(f.heading));
        s.push_back(f.state);
        held.push_back(f.held);
        fl.push_back(r2(f.floor_light));
        gl.push_back(r2(f.gripper_light));
        us.push_back(r2(f.ultrasonic_cm));
        mv.push_back(r2(f.battery_mv));
        tc.push_back(f.touch ? 1 : 0);
        pr.push_back(f.predicates);
        l.push_back(f.left);
        r.push_back(f.right);
        g.push_back(f.gripper);
    }
    d["pose"] = !rec.frames.empty() && rec.frames.front().has_pose;
    d["f"] = {{"t", t}, {"x", x}, {"y", y}, {"h", h}, {"s", s}, {"held", held}, {"fl", fl}, {"gl", gl},
              {"us", us}, {"mv", mv}, {"tc", tc}, {"pr", pr}, {"l", l}, {"r", r}, {"g", g}};
    std::vector<double> objects;
    objects.reserve(rec.objects.size());
    for (double v : rec.objects) objects.push_back(r3(v));
    d["objects"] = objects;
    nlohmann::json events = nlohmann::json::array();
    for (const Event& e : rec.events) events.push_back({{"t", e.t}, {"x", e.x}, {"y", e.y}, {"kind", e.kind}});
    d["events"] = events;
    return d;
}

// The page's script, kept plain: draw(i) paints frame i; everything else moves i.
constexpr const char* kScript = R"JS(
const D = JSON.parse(document.getElementById('data').textContent);
const F = D.f, N = F.t.length;
const cv = document.getElementById('arena'), cx = cv.getContext('2d');
const slider = document.getElementById('time'), playBtn = document.getElementById('play');
const speedSel = document.getElementById('speed');
const S = 40, M = 40;
let i = 0, playing = false, last = null;
if (D.arena) { cv.width = D.arena.w * S + 2 * M; cv.height = D.arena.h * S + 2 * M; } else { cv.width = 400; cv.height = 120; }
const px = x => M + (x + D.arena.w / 2) * S, py = y => M + (D.arena.h / 2 - y) * S;
slider.max = Math.max(0, N - 1);
// Failures on the timeline.
const marks = document.getElementById('marks');
for (const e of D.events) {
  if (e.kind === 'grasp' || e.kind === 'release') continue;
  const m = document.createElement('span');
  m.className = 'mark'; m.title = e.kind + ' at ' + e.t.toFixed(1) + ' s'; m.textContent = e.kind;
  m.style.left = (100 * e.t / Math.max(1e-9, F.t[N - 1])) + '%';
  marks.appendChild(m);
}
function frameAt(t) { let lo = 0, hi = N - 1; while (lo < hi) { const mid = (lo + hi + 1) >> 1; if (F.t[mid] <= t) lo = mid; else hi = mid - 1; } return lo; }
function draw(k) {
  i = Math.max(0, Math.min(N - 1, k));
  slider.value = i;
  const state = D.states[F.s[i]];
  if (D.arena) {
    const A = D.arena, g = Math.round(A.outside / 100 * 255);
    cx.fillStyle = `rgb(${g},${g},${g})`; cx.fillRect(0, 0, cv.width, cv.height);
    cx.beginPath(); cx.roundRect(px(-A.w / 2), py(A.h / 2), A.w * S, A.h * S, A.r * S);
    cx.fillStyle = 'white'; cx.fill(); cx.lineWidth = A.line * S; cx.strokeStyle = 'black'; cx.stroke();
    cx.fillStyle = '#8b5a2b'; const hv = A.hive; cx.fillRect(px(hv[0] - hv[2]), py(hv[1] + hv[3]), 2 * hv[2] * S, 2 * hv[3] * S);
    cx.fillStyle = '#555'; for (const o of A.obstacles) cx.fillRect(px(o[0] - o[2]), py(o[1] + o[3]), 2 * o[2] * S, 2 * o[3] * S);
    // The path so far, coloured by state.
    cx.lineWidth = 2;
    for (let k = 1; k <= i; ++k) { cx.strokeStyle = D.colours[F.s[k]]; cx.beginPath(); cx.moveTo(px(F.x[k - 1]), py(F.y[k - 1])); cx.lineTo(px(F.x[k]), py(F.y[k])); cx.stroke(); }
    for (let o = 0; o < A.nobj; ++o) {
      const b = (i * A.nobj + o) * 2; if (b + 1 >= D.objects.length) break;
      cx.beginPath(); cx.arc(px(D.objects[b]), py(D.objects[b + 1]), A.objr * S, 0, 2 * Math.PI);
      cx.fillStyle = o === F.held[i] ? '#2ca02c' : '#ff7f0e'; cx.fill();
    }
    // The robot: body, jaws (closed when the gripper holds), heading.
    cx.save(); cx.translate(px(F.x[i]), py(F.y[i])); cx.rotate(-F.h[i]);
    cx.fillStyle = D.colours[F.s[i]]; cx.globalAlpha = 0.85; cx.fillRect(-0.9 * S, -0.6 * S, 1.8 * S, 1.2 * S); cx.globalAlpha = 1;
    cx.strokeStyle = 'black'; cx.lineWidth = 2; const jaw = F.held[i] >= 0 ? 0.3 : 0.45;
    cx.beginPath(); cx.moveTo(0.9 * S, -jaw * S); cx.lineTo(1.5 * S, -jaw * S); cx.moveTo(0.9 * S, jaw * S); cx.lineTo(1.5 * S, jaw * S); cx.stroke();
    cx.restore();
  } else {
    cx.fillStyle = 'white'; cx.fillRect(0, 0, cv.width, cv.height);
    cx.fillStyle = D.colours[F.s[i]]; cx.fillRect(10, 10, (cv.width - 20) * (i + 1) / N, 30);
    cx.fillStyle = 'black'; cx.font = '16px sans-serif'; cx.fillText(state, 10, 70);
  }
  document.getElementById('state').textContent = state;
  document.getElementById('clock').textContent = F.t[i].toFixed(2) + ' s';
  document.getElementById('readings').textContent =
    `floor ${F.fl[i].toFixed(1)}  gripper ${F.gl[i].toFixed(1)}  ultrasonic ${F.us[i].toFixed(1)} cm  touch ${F.tc[i]}  battery ${F.mv[i].toFixed(0)} mV` +
    `\npredicates ${F.pr[i]}\nmotors left ${F.l[i]} right ${F.r[i]} gripper ${F.g[i]}`;
  document.body.dataset.state = state;
  document.body.dataset.t = F.t[i].toFixed(3);
}
function inked() { // how many pixels differ from the top-left one: the canvas is not blank
  const p = cx.getImageData(0, 0, cv.width, cv.height).data; let n = 0;
  for (let k = 0; k < p.length; k += 4) if (p[k] !== p[0] || p[k + 1] !== p[1] || p[k + 2] !== p[2]) ++n;
  return n;
}
function tick(now) {
  if (!playing) return;
  if (last !== null) {
    const t = F.t[i] + (now - last) / 1000 * Number(speedSel.value);
    draw(frameAt(t)); if (i >= N - 1) { playing = false; playBtn.textContent = 'play'; }
  }
  last = now; requestAnimationFrame(tick);
}
playBtn.onclick = () => { playing = !playing; playBtn.textContent = playing ? 'pause' : 'play'; last = null; if (playing) requestAnimationFrame(tick); };
slider.oninput = () => draw(Number(slider.value));
const seek = () => { const m = /t=([0-9.]+)/.exec(location.hash); draw(m ? frameAt(Number(m[1])) : 0); document.body.dataset.inked = inked(); };
window.onhashchange = seek;
seek();
)JS";

} // namespace

std::string replay_html(const Recording& rec) {
    std::string json = data_of(rec).dump();
    // A "</script>" inside the data must not end the script element.
    for (std::size_t p = json.find("</"); p != std::string::npos; p = json.find("</", p + 2)) json.replace(p, 2, "<\\/");
    std::ostringstream o;
    o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << (rec.title.empty() ? "forager replay" : rec.title)
      << "</title>\n<style>body{font-family:sans-serif;margin:12px} #bar{position:relative;width:820px} #time{width:820px}"
         " #marks{position:relative;height:16px;width:820px} .mark{position:absolute;color:red;font-size:11px;transform:translateX(-50%)}"
         " pre{background:#f4f4f4;padding:6px;width:808px}</style></head>\n<body>\n"
      << "<h3>" << rec.title << "</h3>\n<canvas id=\"arena\"></canvas>\n"
      << "<div><button id=\"play\">play</button> speed <select id=\"speed\"><option>1</option><option>5</option>"
         "<option selected>20</option><option>100</option></select> <span id=\"clock\"></span> <b id=\"state\"></b></div>\n"
      << "<div id=\"bar\"><input id=\"time\" type=\"range\" min=\"0\" step=\"1\" value=\"0\"><div id=\"marks\"></div></div>\n"
      << "<pre id=\"readings\"></pre>\n<script id=\"data\" type=\"application/json\">" << json << "</script>\n<script>" << kScript
      << "</script>\n</body></html>\n";
    return o.str();
}

Recording recording_from_trace(const std::string& csv_path) {
    std::ifstream in(csv_path);
    if (!in) throw std::runtime_error(csv_path + ": cannot open");
    std::string line;
    if (!std::getline(in, line) || line + "\n" != trace_csv_header())
        throw std::runtime_error(csv_path + ":1: not a forager trace (header differs)");
    Recording rec;
    rec.has_arena = false;
    rec.title = "forager replay " + csv_path;
    int line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        std::vector<std::string> c;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) c.push_back(cell);
        if (c.size() != 14) throw std::runtime_error(csv_path + ":" + std::to_string(line_no) + ": expected 14 fields, found " + std::to_string(c.size()));
        try {
            Frame f;
            f.t = std::stod(c[0]);
            f.has_pose = !c[1].empty();
            if (f.has_pose) {
                f.x = std::stod(c[1]);
                f.y = std::stod(c[2]);
                f.heading = std::stod(c[3]);
            }
            f.floor_light = std::stod(c[4]);
            f.gripper_light = std::stod(c[5]);
            f.ultrasonic_cm = std::stod(c[6]);
            f.touch = c[7] == "1";
            f.battery_mv = std::stod(c[8]);
            f.predicates = c[9];
            f.state = rec.state_index(c[10]);
            f.left = std::stoi(c[11]);
            f.right = std::stoi(c[12]);
            f.gripper = std::stoi(c[13]);
            rec.frames.push_back(f);
        } catch (const std::logic_error&) {
            throw std::runtime_error(csv_path + ":" + std::to_string(line_no) + ": a field is not a number");
        }
    }
    return rec;
}

} // namespace forager::sim
