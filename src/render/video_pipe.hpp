// A video from the frames: raw RGB piped to ffmpeg (when it is installed).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace impulse {

class VideoPipe {
public:
    // path ends in .mp4 (H.264) or .gif. Throws RenderError if ffmpeg is missing or the
    // extension is unknown.
    VideoPipe(const std::string& path, int width, int height, double fps);
    ~VideoPipe();
    void write(const std::vector<std::uint8_t>& rgb);
    // Closes the pipe; throws RenderError if ffmpeg reported a failure.
    void finish();

    static bool ffmpegAvailable();
    // Throws RenderError unless the path ends in .mp4 or .gif and ffmpeg is installed.
    static void checkPath(const std::string& path);

private:
    std::FILE* pipe_ = nullptr;
    std::string path_;
};

}  // namespace impulse
