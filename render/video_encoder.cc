#include "video_encoder.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <stdexcept>
#include <system_error>

#include "base/errors.h"

namespace formation {
namespace {

namespace fs = std::filesystem;

std::string AvError(int code) {
  char buffer[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, buffer, sizeof(buffer));
  return buffer;
}

void Check(int code, const std::string& what) {
  if (code < 0) throw std::runtime_error("video encoder: " + what + ": " + AvError(code));
}

}  // namespace

void CheckVideoSize(int width, int height) {
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw InputError(
        "--width/--height: the video size must be positive and even (H.264 in "
        "yuv420p), got " +
        std::to_string(width) + "x" + std::to_string(height));
  }
}

void CheckVideoContainer(const std::string& path, const std::string& flag) {
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (extension != ".mp4") {
    throw InputError(flag + " '" + path +
                     "': the video is H.264 in an MP4 container; expected a name ending in .mp4" +
                     (extension.empty() ? "" : ", not " + fs::path(path).extension().string()));
  }
}

std::string PrepareOutputPath(const std::string& path) {
  const fs::path output(path);
  if (path.empty() || !output.has_filename()) {
    throw InputError("output video path '" + path + "' does not name a file");
  }
  std::error_code error;
  if (fs::is_directory(output, error)) {
    throw InputError("output video path '" + path + "' is a directory");
  }
  const fs::path directory = output.has_parent_path() ? output.parent_path() : fs::path(".");
  fs::create_directories(directory, error);
  if (error || !fs::is_directory(directory)) {
    throw InputError("output video path '" + path + "': cannot create the directory '" +
                     directory.string() + "'" + (error ? ": " + error.message() : ""));
  }
  std::string temp_name = ".";  // hidden, beside the output (same file system: rename works)
  temp_name += output.filename().string();
  temp_name += ".part-";
  temp_name += std::to_string(getpid());
  return (directory / temp_name).string();
}

struct VideoEncoder::Impl {
  VideoEncoderOptions options;
  std::string temp_path;
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int frames = 0;
  bool finished = false;

  void Open();
  void Drain();
  void Close();
};

void VideoEncoder::Impl::Open() {
  const AVCodec* encoder = avcodec_find_encoder_by_name(options.codec.c_str());
  if (encoder == nullptr || encoder->type != AVMEDIA_TYPE_VIDEO) {
    throw std::runtime_error("video encoder '" + options.codec +
                             "' is not available in this FFmpeg (libavcodec " +
                             AV_STRINGIFY(LIBAVCODEC_VERSION) +
                             "); install an FFmpeg with libx264 (Debian: libavcodec59)");
  }
  Check(avformat_alloc_output_context2(&format, nullptr, "mp4", temp_path.c_str()),
        "cannot set up the MP4 muxer");
  stream = avformat_new_stream(format, nullptr);
  codec = avcodec_alloc_context3(encoder);
  if (stream == nullptr || codec == nullptr)
    throw std::runtime_error("video encoder: out of memory");
  const AVRational rate = av_d2q(options.fps, 100000);
  codec->width = options.width;
  codec->height = options.height;
  codec->pix_fmt = AV_PIX_FMT_YUV420P;
  codec->time_base = av_inv_q(rate);
  codec->framerate = rate;
  codec->gop_size = std::max(1, static_cast<int>(2 * options.fps));  // a keyframe every 2 s
  codec->thread_count = options.threads;
  codec->color_range = AVCOL_RANGE_MPEG;
  codec->colorspace = AVCOL_SPC_BT709;
  codec->color_primaries = AVCOL_PRI_BT709;
  codec->color_trc = AVCOL_TRC_BT709;
  if (format->oformat->flags & AVFMT_GLOBALHEADER) codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  AVDictionary* codec_options = nullptr;
  if (options.codec.rfind("libx264", 0) == 0) {
    av_dict_set(&codec_options, "preset", options.preset.c_str(), 0);
    av_dict_set(&codec_options, "crf", std::to_string(options.crf).c_str(), 0);
    if (!options.x264_params.empty()) {
      av_dict_set(&codec_options, "x264-params", options.x264_params.c_str(), 0);
    }
  }
  const int opened = avcodec_open2(codec, encoder, &codec_options);
  av_dict_free(&codec_options);
  Check(opened, "cannot open " + options.codec);
  Check(avcodec_parameters_from_context(stream->codecpar, codec), "codec parameters");
  stream->time_base = codec->time_base;
  stream->avg_frame_rate = rate;

  const int io = avio_open(&format->pb, temp_path.c_str(), AVIO_FLAG_WRITE);
  if (io < 0) {
    throw InputError("output video path '" + options.path + "': cannot write '" + temp_path +
                     "': " + AvError(io));
  }
  AVDictionary* muxer_options = nullptr;
  av_dict_set(&muxer_options, "movflags", "+faststart", 0);  // index first: plays while loading
  const int header = avformat_write_header(format, &muxer_options);
  av_dict_free(&muxer_options);
  Check(header, "cannot write the MP4 header");

  // BGR24 to yuv420p at the same size is one of swscale's special-cased conversions.
  const AVPixelFormat input =
      options.input == PixelOrder::kBgr ? AV_PIX_FMT_BGR24 : AV_PIX_FMT_RGB24;
  sws = sws_getContext(options.width, options.height, input, options.width, options.height,
                       AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (sws == nullptr) throw std::runtime_error("video encoder: sws_getContext failed");
  // Full-range RGB to limited-range BT.709 YUV, as tagged on the stream.
  sws_setColorspaceDetails(sws, sws_getCoefficients(SWS_CS_ITU709), 1,
                           sws_getCoefficients(SWS_CS_ITU709), 0, 0, 1 << 16, 1 << 16);
  frame = av_frame_alloc();
  packet = av_packet_alloc();
  if (frame == nullptr || packet == nullptr)
    throw std::runtime_error("video encoder: out of memory");
  frame->format = AV_PIX_FMT_YUV420P;
  frame->width = options.width;
  frame->height = options.height;
  Check(av_frame_get_buffer(frame, 0), "cannot allocate a frame");
}

void VideoEncoder::Impl::Drain() {
  while (true) {
    const int received = avcodec_receive_packet(codec, packet);
    if (received == AVERROR(EAGAIN) || received == AVERROR_EOF) return;
    Check(received, "encoding failed");
    av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
    packet->stream_index = stream->index;
    Check(av_interleaved_write_frame(format, packet), "cannot write to " + temp_path);
  }
}

void VideoEncoder::Impl::Close() {
  av_packet_free(&packet);
  av_frame_free(&frame);
  sws_freeContext(sws);
  sws = nullptr;
  avcodec_free_context(&codec);
  if (format != nullptr) {
    if (format->pb != nullptr) avio_closep(&format->pb);
    avformat_free_context(format);
    format = nullptr;
  }
}

VideoEncoder::VideoEncoder(const VideoEncoderOptions& options) : impl_(new Impl) {
  CheckVideoContainer(options.path);
  CheckVideoSize(options.width, options.height);
  if (!(options.fps > 0) || options.fps > 1000) {
    throw InputError("--fps: the frame rate must be in (0, 1000], got " +
                     std::to_string(options.fps));
  }
  av_log_set_level(AV_LOG_ERROR);  // x264 prints its statistics otherwise
  impl_->options = options;
  impl_->temp_path = PrepareOutputPath(options.path);
  try {
    impl_->Open();
  } catch (...) {
    impl_->Close();
    std::error_code ignored;
    fs::remove(impl_->temp_path, ignored);
    throw;
  }
}

VideoEncoder::~VideoEncoder() {
  if (!impl_->finished) {
    impl_->Close();
    std::error_code ignored;
    fs::remove(impl_->temp_path, ignored);
  }
}

void VideoEncoder::AddFrame(const uint8_t* pixels, bool bottom_up) {
  Impl& s = *impl_;
  if (s.finished) throw std::logic_error("VideoEncoder::AddFrame after Finish");
  Check(av_frame_make_writable(s.frame), "frame not writable");
  const int stride = 3 * s.options.width;
  // A negative stride walks the rows from the last one up: the flip needs no copy (at a small
  // conversion cost, docs/rendering.md).
  const uint8_t* source[1] = {
      bottom_up ? pixels + static_cast<size_t>(s.options.height - 1) * stride : pixels};
  const int source_stride[1] = {bottom_up ? -stride : stride};
  sws_scale(s.sws, source, source_stride, 0, s.options.height, s.frame->data, s.frame->linesize);
  s.frame->pts = s.frames++;
  Check(avcodec_send_frame(s.codec, s.frame), "cannot send a frame to " + s.options.codec);
  s.Drain();
}

void VideoEncoder::Finish() {
  Impl& s = *impl_;
  if (s.finished) return;
  Check(avcodec_send_frame(s.codec, nullptr), "cannot flush " + s.options.codec);
  s.Drain();
  Check(av_write_trailer(s.format), "cannot finish the MP4");
  s.Close();
  std::error_code error;
  fs::rename(s.temp_path, s.options.path, error);
  if (error) {
    std::error_code ignored;
    fs::remove(s.temp_path, ignored);
    throw std::runtime_error("cannot rename '" + s.temp_path + "' to '" + s.options.path +
                             "': " + error.message());
  }
  s.finished = true;
}

int VideoEncoder::frames() const { return impl_->frames; }
const std::string& VideoEncoder::temp_path() const { return impl_->temp_path; }

}  // namespace formation
