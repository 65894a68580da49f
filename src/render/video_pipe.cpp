#include "video_pipe.hpp"

#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "render_error.hpp"

namespace impulse {

bool VideoPipe::ffmpegAvailable() { return std::system("command -v ffmpeg >/dev/null 2>&1") == 0; }

namespace {
std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}
}  // namespace

void VideoPipe::checkPath(const std::string& path) {
    const std::string ext = std::filesystem::path(path).extension().string();
    if (ext != ".mp4" && ext != ".gif")
        throw RenderError("--video " + path + ": the file name must end in .mp4 or .gif");
    if (!ffmpegAvailable())
        throw RenderError("--video needs ffmpeg, which is not installed (apt-get install ffmpeg); "
                          "the PNG frames can be rendered without it");
}

VideoPipe::VideoPipe(const std::string& path, int width, int height, double fps) : path_(path) {
    checkPath(path);
    const std::string ext = std::filesystem::path(path).extension().string();
    std::ostringstream cmd;
    cmd << "ffmpeg -y -loglevel error -f rawvideo -pix_fmt rgb24 -s " << width << "x" << height << " -r " << fps
        << " -i - ";
    if (ext == ".gif") cmd << "-vf 'split[a][b];[a]palettegen[p];[b][p]paletteuse' ";
    else cmd << "-c:v libx264 -preset veryfast -pix_fmt yuv420p ";
    cmd << quoted(path);
    pipe_ = popen(cmd.str().c_str(), "w");
    if (!pipe_) throw RenderError("cannot start ffmpeg for " + path);
}

VideoPipe::~VideoPipe() {
    if (pipe_) pclose(pipe_);
}

void VideoPipe::write(const std::vector<std::uint8_t>& rgb) {
    if (std::fwrite(rgb.data(), 1, rgb.size(), pipe_) != rgb.size())
        throw RenderError("ffmpeg stopped taking frames for " + path_ + " (see its message above)");
}

void VideoPipe::finish() {
    const int status = pclose(pipe_);
    pipe_ = nullptr;
    if (status != 0) throw RenderError("ffmpeg failed to write " + path_);
}

}  // namespace impulse
