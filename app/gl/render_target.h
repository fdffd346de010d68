// An offscreen colour + depth framebuffer that a view draws into and then
// shows with ImGui::Image. Keeps every view's GL state out of ImGui's pass.
#pragma once

#include "app/gl/gl.h"

namespace wb::gui {

class RenderTarget {
public:
    RenderTarget() = default;
    ~RenderTarget();
    RenderTarget(const RenderTarget&) = delete;
    RenderTarget& operator=(const RenderTarget&) = delete;

    // (Re)allocates when the size changes, binds the framebuffer, sets the
    // viewport and clears to `clear` (RGBA). end() restores the window's.
    void begin(int width, int height, const float clear[4]);
    // Binds again without clearing, to keep drawing into what is there.
    void resume();
    void end();
    // Copies colour and depth of `source` (same size) into this target,
    // which must be bound.
    void copy_from(const RenderTarget& source);

    GLuint texture() const { return color_; }
    int width() const { return width_; }
    int height() const { return height_; }

private:
    void allocate(int width, int height);
    GLuint framebuffer_ = 0, color_ = 0, depth_ = 0;
    int width_ = 0, height_ = 0;
    GLint previous_viewport_[4] = {};
};

}  // namespace wb::gui
