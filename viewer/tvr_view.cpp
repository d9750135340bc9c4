// tvr-view (`tvr view SOURCE [flags]`): an SDL2 window that renders the volume with the
// reference renderer (or, with --rtl, through the Verilated core) as the view is turned.
// Mouse: drag to turn, wheel to zoom. Keys and the panel (Dear ImGui): viewer/README.md.
// --screenshot FILE --frames N: N views turned by --turn DEG of azimuth each, then the window's
// pixels of the last one written to FILE, and exit (works under Xvfb).
// Exit codes as tvr: 0 success, 1 a failed volume, frame or window, 2 a bad command line.
#include <SDL.h>
#include <SDL_opengl.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <iostream>
#include <mutex>
#include <thread>

#include "backends/imgui_impl_opengl3.h"
#include "backends/imgui_impl_sdl.h"
#include "frame_source.h"
#include "imgui.h"
#include "tvr/image_io.h"
#include "tvr/tf.h"

namespace {

using tvr_view::Frame;
using tvr_view::ViewerState;

constexpr int kPanelW = 340;

struct ViewerOptions {
  std::string screenshot;
  int frames = 0;
  double turn = 10;
  int scale = 0;  // 0: 1, or 2 with --rtl
  bool rtl = false;
};

// Renders the latest requested state on its own thread, so the window keeps answering while a
// frame (an RTL frame takes seconds) is being made.
class RenderWorker {
 public:
  explicit RenderWorker(const tvr_view::Session& s) : session_(s), thread_([this] { loop(); }) {}
  ~RenderWorker() {
    {
      std::lock_guard<std::mutex> l(m_);
      quit_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  void request(const ViewerState& s) {
    {
      std::lock_guard<std::mutex> l(m_);
      if (has_request_ && pending_ == s) return;
      pending_ = s;
      has_request_ = true;
    }
    cv_.notify_all();
  }
  bool busy() {
    std::lock_guard<std::mutex> l(m_);
    return has_request_ || working_;
  }
  // A finished frame, once.
  bool take(Frame& out) {
    std::lock_guard<std::mutex> l(m_);
    if (!has_result_) return false;
    out = std::move(result_);
    has_result_ = false;
    return true;
  }

 private:
  void loop() {
    std::unique_lock<std::mutex> l(m_);
    for (;;) {
      cv_.wait(l, [this] { return quit_ || has_request_; });
      if (quit_) return;
      const ViewerState s = pending_;
      has_request_ = false;
      working_ = true;
      l.unlock();
      Frame f = tvr_view::render_state(session_, s);
      l.lock();
      working_ = false;
      result_ = std::move(f);
      has_result_ = true;
    }
  }
  const tvr_view::Session& session_;
  std::mutex m_;
  std::condition_variable cv_;
  ViewerState pending_;
  bool has_request_ = false, working_ = false, has_result_ = false, quit_ = false;
  Frame result_;
  std::thread thread_;
};

struct Window {
  SDL_Window* win = nullptr;
  SDL_GLContext gl = nullptr;
  GLuint tex = 0;
  int tex_w = 0, tex_h = 0;
  ~Window() {
    if (gl) {
      ImGui_ImplOpenGL3_Shutdown();
      ImGui_ImplSDL2_Shutdown();
      ImGui::DestroyContext();
      if (tex) glDeleteTextures(1, &tex);
      SDL_GL_DeleteContext(gl);
    }
    if (win) SDL_DestroyWindow(win);
    SDL_Quit();
  }
};

void open_window(Window& w, int width, int height, bool hidden) {
  if (SDL_Init(SDL_INIT_VIDEO) != 0)
    throw tvr::Error(std::string("no window: ") + SDL_GetError() + " (is DISPLAY set? headless: xvfb-run tvr view ...)");
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_PROFILE_MASK, SDL_GL_CONTEXT_PROFILE_CORE);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MAJOR_VERSION, 3);
  SDL_GL_SetAttribute(SDL_GL_CONTEXT_MINOR_VERSION, 2);
  SDL_GL_SetAttribute(SDL_GL_DOUBLEBUFFER, 1);
  const Uint32 flags = SDL_WINDOW_OPENGL | (hidden ? 0 : SDL_WINDOW_RESIZABLE);
  w.win = SDL_CreateWindow("tvr view", SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED, width, height, flags);
  if (!w.win) throw tvr::Error(std::string("no window: ") + SDL_GetError());
  w.gl = SDL_GL_CreateContext(w.win);
  if (!w.gl) throw tvr::Error(std::string("no OpenGL 3.2 context: ") + SDL_GetError());
  SDL_GL_SetSwapInterval(hidden ? 0 : 1);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini beside the user's files
  ImGui::StyleColorsDark();
  ImGui_ImplSDL2_InitForOpenGL(w.win, w.gl);
  ImGui_ImplOpenGL3_Init("#version 150");
  glGenTextures(1, &w.tex);
  glBindTexture(GL_TEXTURE_2D, w.tex);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

void upload(Window& w, const tvr::Image& img) {
  glBindTexture(GL_TEXTURE_2D, w.tex);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, img.w, img.h, 0, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  w.tex_w = img.w;
  w.tex_h = img.h;
}

// The window's pixels (the back buffer after drawing), top row first.
tvr::Image read_window(SDL_Window* win) {
  int w = 0, h = 0;
  SDL_GL_GetDrawableSize(win, &w, &h);
  std::vector<uint32_t> px(size_t(w) * h);
  glPixelStorei(GL_PACK_ALIGNMENT, 4);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  tvr::Image img;
  img.w = w;
  img.h = h;
  img.rgba.resize(px.size());
  img.depth.assign(px.size(), tvr::kNoDepth);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) img.rgba[size_t(y) * w + x] = px[size_t(h - 1 - y) * w + x] | 0xff000000u;
  return img;
}

template <class T>
int index_of(const std::vector<T>& v, const T& x) {
  for (size_t i = 0; i < v.size(); ++i)
    if (v[i] == x) return int(i);
  return 0;
}

// Keyboard shortcuts (when the panel does not have the keyboard). Returns false to quit.
bool on_key(SDL_Keycode k, ViewerState& s, const std::vector<std::string>& tfs, const Frame& shown) {
  const int mode = index_of(tvr_view::kModes, s.mode);
  switch (k) {
    case SDLK_ESCAPE:
    case SDLK_q: return false;
    case SDLK_1: case SDLK_2: case SDLK_3: case SDLK_4: case SDLK_5: case SDLK_6:
      s.mode = tvr_view::kModes[size_t(k - SDLK_1)];
      break;
    case SDLK_LEFT: tvr_view::turn(s, -5, 0); break;
    case SDLK_RIGHT: tvr_view::turn(s, 5, 0); break;
    case SDLK_UP: tvr_view::turn(s, 0, 5); break;
    case SDLK_DOWN: tvr_view::turn(s, 0, -5); break;
    case SDLK_PLUS: case SDLK_EQUALS: case SDLK_KP_PLUS: s.zoom = std::min(16.0, s.zoom * 1.25); break;
    case SDLK_MINUS: case SDLK_KP_MINUS: s.zoom = std::max(0.25, s.zoom / 1.25); break;
    case SDLK_LEFTBRACKET: s.threshold = std::max(0, s.threshold - 5); break;
    case SDLK_RIGHTBRACKET: s.threshold = std::min(255, s.threshold + 5); break;
    case SDLK_t: s.tf = tfs[size_t(index_of(tfs, s.tf) + 1) % tfs.size()]; break;
    case SDLK_s: s.shade = !s.shade; break;
    case SDLK_m: s.smooth_k = s.smooth_k == 0 ? 3 : s.smooth_k == 3 ? 5 : 0; break;
    case SDLK_x: s.preset = tvr_view::kSlicePresets[size_t(index_of(tvr_view::kSlicePresets, s.preset) + 1) % 3]; break;
    case SDLK_PAGEUP: s.position = std::min(1.0, s.position + 0.02); break;
    case SDLK_PAGEDOWN: s.position = std::max(0.0, s.position - 0.02); break;
    case SDLK_r: s.azimuth = s.elevation = 0; s.zoom = 1; break;
    case SDLK_p: std::printf("%s\n", tvr_view::shell_line(shown.args).c_str()); std::fflush(stdout); break;
    default: (void)mode; break;
  }
  return true;
}

void draw_panel(ViewerState& s, const std::vector<std::string>& tfs, const Frame& shown, bool busy, bool rtl,
                double ui_ms, int x0, int height) {
  ImGui::SetNextWindowPos(ImVec2(float(x0), 0));
  ImGui::SetNextWindowSize(ImVec2(float(kPanelW), float(height)));
  ImGui::Begin("tvr", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  ImGui::Text("%s renderer%s", rtl ? "RTL (Verilated tvr_top)" : "software", busy ? "  (rendering...)" : "");
  if (shown.error.empty()) {
    ImGui::Text("frame %.1f ms   window %.0f fps", shown.ms, ui_ms > 0 ? 1000.0 / ui_ms : 0.0);
    if (rtl) ImGui::Text("cycles %llu   %s", (unsigned long long)shown.cycles,
                         shown.exact == 1 ? "== reference" : shown.exact == 0 ? "DIFFERS from the reference" : "");
    ImGui::TextWrapped("%s", shown.info.c_str());
  } else {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.3f, 1), "error:");
    ImGui::TextWrapped("%s", shown.error.c_str());
  }
  ImGui::Separator();
  int mode = index_of(tvr_view::kModes, s.mode);
  const char* modes[] = {"firsthit", "average", "mip", "minip", "composite", "slice"};
  if (ImGui::Combo("mode (1-6)", &mode, modes, 6)) s.mode = modes[mode];
  if (s.mode != "slice") {
    float az = float(s.azimuth), el = float(s.elevation), zoom = float(s.zoom);
    if (ImGui::SliderFloat("azimuth", &az, -180, 180, "%.1f")) s.azimuth = az;
    if (ImGui::SliderFloat("elevation", &el, -90, 90, "%.1f")) s.elevation = el;
    if (ImGui::SliderFloat("zoom (wheel)", &zoom, 0.25f, 16, "%.2f", ImGuiSliderFlags_Logarithmic)) s.zoom = zoom;
  }
  if (s.mode == "firsthit") ImGui::SliderInt("threshold ([ ])", &s.threshold, 0, 255);
  if (s.mode == "composite") {
    int tf = index_of(tfs, s.tf);
    std::vector<const char*> names;
    for (const std::string& n : tfs) names.push_back(n.c_str());
    if (ImGui::Combo("transfer fn (t)", &tf, names.data(), int(names.size()))) s.tf = tfs[size_t(tf)];
  }
  if (s.mode == "firsthit" || s.mode == "composite") {
    ImGui::Checkbox("Phong shading (s)", &s.shade);
    if (s.shade) {
      int k = s.smooth_k / 2;  // 0, 1, 2
      const char* ks[] = {"off", "3x3", "5x5"};
      if (ImGui::Combo("smoothing (m)", &k, ks, 3)) s.smooth_k = k * 2 + (k ? 1 : 0);
    }
  }
  if (s.mode == "slice") {
    int p = index_of(tvr_view::kSlicePresets, s.preset);
    const char* ps[] = {"axial", "sagittal", "coronal"};
    if (ImGui::Combo("plane (x)", &p, ps, 3)) s.preset = ps[p];
    float pos = float(s.position);
    if (ImGui::SliderFloat("position (PgUp/Dn)", &pos, 0, 1, "%.3f")) s.position = pos;
  }
  ImGui::Separator();
  ImGui::TextWrapped("%s", tvr_view::shell_line(shown.args).c_str());
  ImGui::Separator();
  ImGui::TextDisabled("drag: turn  wheel: zoom  arrows: turn 5 deg\nr: reset  p: print the command  q: quit");
  ImGui::End();
}

int run(int argc, char** argv) {
  ViewerOptions vo;
  tvr::CliParser parser("tvr");
  parser.add_command("view", "an interactive window (tvr-view)");
  parser.add_switch("--rtl", "render through the Verilated core (P = 4 or 1; default viewport 128x128)",
                    [&] { vo.rtl = true; });
  parser.add_option("--screenshot", "FILE", "no interaction: render --frames views, write the window's pixels, exit",
                    [&](const std::string& v) { vo.screenshot = v; });
  parser.add_option("--frames", "N", "views for --screenshot, turned by --turn each (default 1)",
                    [&](const std::string& v) { vo.frames = int(tvr::parse_int("--frames", v, 1, 100000)); });
  parser.add_option("--turn", "DEG", "azimuth step between the --screenshot views (default 10)",
                    [&](const std::string& v) { vo.turn = tvr::parse_real("--turn", v, -360, 360); });
  parser.add_option("--scale", "N", "window pixels per image pixel, 1..8 (default 1; 2 with --rtl)",
                    [&](const std::string& v) { vo.scale = int(tvr::parse_int("--scale", v, 1, 8)); });

  std::vector<std::string> args{"view"};
  int first = 1;
  if (argc > 1 && std::string(argv[1]) == "view") first = 2;  // `tvr view ...` passes its command on
  for (int i = first; i < argc; ++i) args.emplace_back(argv[i]);
  const tvr::CliOptions o = parser.parse(args);
  if (o.help) {
    std::cout << parser.usage();
    return 0;
  }
  if (vo.frames && vo.screenshot.empty()) throw tvr::UsageError("--frames needs --screenshot FILE");
  if (!vo.screenshot.empty() && !vo.frames) vo.frames = 1;

  tvr_view::Session session;
  session.rtl = vo.rtl;
  std::vector<std::string> user(args.begin() + 1, args.end());
  session.flags = tvr_view::split_flags(user, session.source);
  for (auto it = session.flags.begin(); it != session.flags.end();) {  // the viewer's own flags
    const std::string& f = it->first;
    if (f == "--screenshot" || f == "--frames" || f == "--turn" || f == "--scale") it = session.flags.erase(it);
    else ++it;
  }
  bool viewport_given = false;
  for (const auto& f : session.flags) viewport_given |= f.first == "--viewport";
  if (vo.rtl && !viewport_given) session.flags.emplace_back("--viewport", "128x128");
  const int scale = vo.scale ? vo.scale : vo.rtl ? 2 : 1;
  session.volume = tvr::load_source(o);
  session.renderer = std::make_unique<tvr::FastRenderer>(session.volume, o.threads);

  ViewerState state = tvr_view::initial_state(o, session.flags);
  const std::vector<std::string> tfs = tvr::tf_preset_names();
  std::vector<std::string> tf_choices = tfs;
  if (std::find(tfs.begin(), tfs.end(), state.tf) == tfs.end()) tf_choices.push_back(state.tf);  // a --tf file

  // The first frame before the window opens: a bad view fails here with exit 1.
  Frame shown = tvr_view::render_state(session, state);
  if (!shown.error.empty()) throw tvr::Error(shown.error);
  const int img_w = shown.image.w * scale, img_h = shown.image.h * scale;
  const bool headless = !vo.screenshot.empty();
  Window w;
  open_window(w, img_w + kPanelW, std::max(img_h, 520), headless);
  upload(w, shown.image);

  RenderWorker worker(session);
  bool dragging = false;
  auto last = std::chrono::steady_clock::now();
  double ui_ms = 0;
  for (int frame = 0;; ++frame) {
    SDL_Event e;
    while (SDL_PollEvent(&e)) {
      ImGui_ImplSDL2_ProcessEvent(&e);
      const ImGuiIO& io = ImGui::GetIO();
      if (e.type == SDL_QUIT) return 0;
      if (headless) continue;
      if (e.type == SDL_MOUSEBUTTONDOWN && e.button.button == SDL_BUTTON_LEFT && !io.WantCaptureMouse) dragging = true;
      if (e.type == SDL_MOUSEBUTTONUP && e.button.button == SDL_BUTTON_LEFT) dragging = false;
      if (e.type == SDL_MOUSEMOTION && dragging) tvr_view::turn(state, e.motion.xrel * 0.5, -e.motion.yrel * 0.5);
      if (e.type == SDL_MOUSEWHEEL && !io.WantCaptureMouse)
        state.zoom = std::min(16.0, std::max(0.25, state.zoom * (e.wheel.y > 0 ? 1.1 : 1 / 1.1)));
      if (e.type == SDL_KEYDOWN && !io.WantCaptureKeyboard && !on_key(e.key.keysym.sym, state, tf_choices, shown))
        return 0;
    }
    if (headless) {
      // View `frame` of --frames (the first one is rendered already), rendered before it is drawn.
      if (frame > 0) {
        tvr_view::turn(state, vo.turn, 0);
        shown = tvr_view::render_state(session, state);
        if (!shown.error.empty()) throw tvr::Error(shown.error);
        upload(w, shown.image);
      }
    } else {
      worker.request(state);
      Frame done;
      if (worker.take(done)) {
        shown = std::move(done);
        if (shown.error.empty()) upload(w, shown.image);
      }
    }

    int win_w = 0, win_h = 0;
    SDL_GL_GetDrawableSize(w.win, &win_w, &win_h);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplSDL2_NewFrame();
    ImGui::NewFrame();
    ImGui::GetBackgroundDrawList()->AddImage((ImTextureID)(intptr_t)w.tex, ImVec2(0, 0),
                                             ImVec2(float(w.tex_w * scale), float(w.tex_h * scale)));
    ViewerState before = state;
    draw_panel(state, tf_choices, shown, !headless && worker.busy(), vo.rtl, ui_ms, std::max(img_w, win_w - kPanelW), win_h);
    if (headless) state = before;  // the panel is drawn, not used
    ImGui::Render();
    glViewport(0, 0, win_w, win_h);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (headless && frame + 1 == vo.frames) {
      glFinish();
      tvr::write_image(vo.screenshot, read_window(w.win), tvr::ImageKind::Rgb8);
      std::printf("tvr view: %d views, the last (%s) written to %s (%dx%d window, image at 0,0 scale %d)\n", vo.frames,
                  tvr_view::shell_line(shown.args).c_str(), vo.screenshot.c_str(), win_w, win_h, scale);
      if (vo.rtl)
        std::printf("tvr view: RTL frame %llu cycles, %s the reference\n", (unsigned long long)shown.cycles,
                    shown.exact == 1 ? "equal to" : "DIFFERENT from");
      return 0;
    }
    SDL_GL_SwapWindow(w.win);
    const auto now = std::chrono::steady_clock::now();
    ui_ms = 0.9 * ui_ms + 0.1 * std::chrono::duration<double, std::milli>(now - last).count();
    last = now;
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const tvr::UsageError& e) {
    std::cerr << "tvr view: " << e.what() << "\n(tvr view --help lists the flags)\n";
    return 2;
  } catch (const tvr::Error& e) {
    std::cerr << "tvr view: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tvr view: internal error: " << e.what() << "\n";
    return 1;
  }
}
