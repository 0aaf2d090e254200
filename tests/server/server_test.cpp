// The service end to end on loopback: create, watch, render (frames equal
// `murk render`'s files byte for byte), restart, bad requests and their codes,
// deadlines and cancellation, reflection, TLS and the bearer token, kill -9
// mid-solve.

#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <random>
#include <set>
#include <thread>

#include <google/protobuf/unknown_field_set.h>
#include <grpcpp/generic/generic_stub.h>
#include <grpcpp/grpcpp.h>

#include "murk/client/service/service_client.h"
#include "murk/core/image/image_io.h"
#include "murk/server/api/server.h"

extern char** environ;

namespace murk {
namespace {

namespace fs = std::filesystem;
using client::ClientOptions;
using client::RpcError;
using client::ServiceClient;

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string data(const std::string& name) { return slurp(std::string(MURK_SOURCE_DIR) + "/tests/data/" + name); }

// A fresh data directory per test.
std::string temp_dir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("murk_server_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  fs::create_directories(p);
  return p.string();
}

server::ServerOptions options(const std::string& dir) {
  server::ServerOptions o;
  o.address = "127.0.0.1:0";
  o.store.data_dir = dir;
  o.log = false;
  return o;
}

ClientOptions client_for(int port) {
  ClientOptions c;
  c.address = "127.0.0.1:" + std::to_string(port);
  c.deadline_s = 20;
  c.solve_timeout_s = 120;
  c.stream_deadline_s = 120;
  c.retries = 1;
  return c;
}

// The scene name the store holds mid-solve (StoreOptions::hold_scene), so that
// a test can watch, cancel or kill a solve at a known point on any machine.
constexpr const char* kHeldScene = "held";

// A small scene that a server holding `kHeldScene` keeps unsolved until it is
// cancelled, killed or stopped; elsewhere it solves in about a second.
std::string held_scene() {
  return std::string("name: ") + kHeldScene + "\n" +
         "domain: {size: [4, 4, 3], origin: [-2, -2, 0]}\n"
         "water: {preset: turbid_harbor}\n"
         "lights: [{type: point, position: [0, 0, 2.5], power_w: 50}]\n"
         "solver: {quality: fast, grid: [12, 12, 9]}\n";
}

// Polls until `done` holds for what `get` returns, or two minutes pass (a
// bound for a stuck server, not a race: every caller waits on a condition).
template <class Get, class Done>
auto wait_until(Get get, Done done) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::minutes(2);
  auto value = get();
  while (!done(value) && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    value = get();
  }
  return value;
}

grpc::StatusCode code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const RpcError& e) {
    return e.code();
  }
  return grpc::OK;
}

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const RpcError& e) {
    return e.what();
  }
  return "";
}

v1::RenderTrajectoryRequest render_request(const std::string& volume) {
  v1::RenderTrajectoryRequest r;
  r.set_name(volume);
  r.set_render_yaml(data("small_pass.render.yaml"));
  return r;
}

TEST(Server, CreateWatchRenderEqualsMurkRender) {
  const std::string dir = temp_dir("render");
  server::Server server(options(dir + "/store"));
  ServiceClient c(client_for(server.port()));
  EXPECT_TRUE(c.healthy());

  const auto created = c.create_volume(data("small_coastal.yaml"));
  EXPECT_FALSE(created.reused());
  const std::string name = created.name();
  ASSERT_EQ(name.rfind("volumes/", 0), 0u) << name;
  int updates = 0;
  const v1::Volume solved = c.wait_solved(name, [&](const v1::Volume&) { ++updates; });
  EXPECT_EQ(solved.state(), v1::VOLUME_STATE_SOLVED);
  EXPECT_GE(updates, 1);
  EXPECT_NE(solved.report().find("balance"), std::string::npos) << solved.report();
  // The same content is the same volume.
  const auto again = c.create_volume(data("small_coastal.yaml"));
  EXPECT_TRUE(again.reused());
  EXPECT_EQ(again.name(), name);

  std::vector<v1::RenderedFrame> frames;
  c.render_trajectory(render_request(name), [&](v1::RenderedFrame& f) {
    frames.push_back(f);
    return true;
  });
  ASSERT_EQ(frames.size(), 3u);

  // The same scene solved and rendered by the command line.
  const std::string scene = dir + "/scene.yaml", vol = dir + "/v.murkvol", out = dir + "/frames";
  std::ofstream(scene) << data("small_coastal.yaml");
  const std::string cmd = std::string(MURK_CLI) + " solve " + scene + " -o " + vol + " --quiet > /dev/null && " +
                          MURK_CLI + " render " + vol + " --trajectory " + MURK_SOURCE_DIR +
                          "/tests/data/small_pass.render.yaml -o " + out + " --quiet > /dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  for (int i = 0; i < 3; ++i) {
    const auto& f = frames[std::size_t(i)];
    EXPECT_EQ(f.index(), i) << "frames arrive in order";
    EXPECT_EQ(f.frames(), 3);
    EXPECT_EQ(f.image().encoding(), v1::IMAGE_ENCODING_PNG8);
    char file[64];
    std::snprintf(file, sizeof file, "/frame_%05d.png", i);
    EXPECT_EQ(f.image().data(), slurp(out + file)) << "frame " << i << " differs from murk render's";
    const image::Bytes bytes(f.image().data().begin(), f.image().data().end());
    const image::FloatImage img = image::decode_float_image(bytes, "png");
    EXPECT_EQ(img.width, 48);
    EXPECT_EQ(img.height, 36);
    EXPECT_EQ(f.truth().intrinsics().width(), 48);
    EXPECT_EQ(f.truth().intrinsics().distortion_size(), 5);
  }
  // One frame, as float band radiances.
  v1::RenderFrameRequest one;
  one.set_name(name);
  one.set_render_yaml(data("small_pass.render.yaml"));
  one.set_index(1);
  one.set_encoding(v1::IMAGE_ENCODING_EXR);
  one.set_include_mask(true);
  const v1::RenderedFrame f1 = c.render_frame(one);
  const image::FloatImage exr =
      image::decode_float_image(image::Bytes(f1.image().data().begin(), f1.image().data().end()), "exr");
  EXPECT_EQ(exr.channel_names.size(), 11u);
  EXPECT_FALSE(f1.truth().mask_png().empty());
  EXPECT_FALSE(f1.truth().labels_png().empty());
  EXPECT_EQ(f1.truth().truth_version(), 2);
  ASSERT_EQ(f1.truth().cables_size(), 1) << "the scene's one cable";
  EXPECT_EQ(f1.truth().followed_label(), 1);
  EXPECT_EQ(f1.truth().followed_cable(), f1.truth().cables(0).id());
  const auto stats = c.stats();
  EXPECT_EQ(stats.frames_rendered(), 4);
  EXPECT_EQ(stats.solves_completed(), 1);
  fs::remove_all(dir);
}

TEST(Server, RestartKeepsSolvedVolumes) {
  const std::string dir = temp_dir("restart");
  std::string name;
  {
    server::Server server(options(dir));
    ServiceClient c(client_for(server.port()));
    name = c.create_volume(data("small_coastal.yaml")).name();
    c.wait_solved(name);
  }
  server::Server server(options(dir));
  ServiceClient c(client_for(server.port()));
  const v1::Volume v = c.get_volume(name);
  EXPECT_EQ(v.state(), v1::VOLUME_STATE_SOLVED);
  EXPECT_EQ(c.list_volumes().size(), 1u);
  v1::RenderFrameRequest r;
  r.set_name(name);
  r.set_render_yaml(data("small_pass.render.yaml"));
  EXPECT_FALSE(c.render_frame(r).image().data().empty());
  EXPECT_EQ(c.stats().cache_misses(), 1) << "the volume was read back from its file";
  c.delete_volume(name);
  EXPECT_EQ(code_of([&] { c.get_volume(name); }), grpc::NOT_FOUND);
  EXPECT_FALSE(fs::exists(dir + "/volumes/" + name.substr(8) + ".murkvol"));
  fs::remove_all(dir);
}

TEST(Server, StartUpSolvesAgainAVolumeWhoseFileIsDamaged) {
  const std::string dir = temp_dir("damaged");
  std::string name;
  {
    server::Server server(options(dir));
    ServiceClient c(client_for(server.port()));
    name = c.create_volume(data("small_coastal.yaml")).name();
    c.wait_solved(name);
  }
  // A flipped byte in the middle of the file: its checksum no longer holds.
  const std::string file = dir + "/volumes/" + name.substr(8) + ".murkvol";
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(static_cast<std::streamoff>(fs::file_size(file) / 2));
    const char byte = static_cast<char>(f.get());
    f.seekp(static_cast<std::streamoff>(fs::file_size(file) / 2));
    f.put(static_cast<char>(byte ^ 0x5a));
  }
  server::Server server(options(dir));
  ServiceClient c(client_for(server.port()));
  const v1::Volume v = c.get_volume(name);
  EXPECT_TRUE(v.resumed()) << "the damaged volume is solved again";
  EXPECT_NE(v.state(), v1::VOLUME_STATE_FAILED) << v.error();
  const v1::Volume again = c.wait_solved(name);
  EXPECT_EQ(again.state(), v1::VOLUME_STATE_SOLVED);
  v1::RenderFrameRequest r;
  r.set_name(name);
  r.set_render_yaml(data("small_pass.render.yaml"));
  EXPECT_FALSE(c.render_frame(r).image().data().empty()) << "the new file reads back whole";
  fs::remove_all(dir);
}

TEST(Server, CacheEvictsTheLeastRecentlyUsed) {
  const std::string dir = temp_dir("cache");
  auto o = options(dir);
  o.store.cache_bytes = 1;  // room for the newest volume only
  server::Server server(o);
  ServiceClient c(client_for(server.port()));
  std::string other = data("small_coastal.yaml");
  other.replace(other.find("grid: [8, 8, 6]"), 15, "grid: [6, 6, 6]");
  const std::string a = c.create_volume(data("small_coastal.yaml")).name();
  c.wait_solved(a);
  const std::string b = c.create_volume(other).name();
  c.wait_solved(b);  // b is cached, a was evicted
  auto frame = [&](const std::string& name) {
    v1::RenderFrameRequest r;
    r.set_name(name);
    r.set_render_yaml(data("small_pass.render.yaml"));
    return c.render_frame(r).image().data().size();
  };
  // Paging: one volume per page, both found, in id order.
  const auto listed = c.list_volumes(1);
  ASSERT_EQ(listed.size(), 2u);
  EXPECT_LT(listed[0].name(), listed[1].name());
  EXPECT_GT(frame(a), 0u);  // miss: read back from its file
  EXPECT_GT(frame(a), 0u);  // hit
  EXPECT_GT(frame(b), 0u);  // miss: a's load evicted it
  EXPECT_GT(frame(a), 0u);  // miss again
  const auto s = c.stats();
  EXPECT_EQ(s.cache_hits(), 1);
  EXPECT_EQ(s.cache_misses(), 3);
  fs::remove_all(dir);
}

TEST(Server, BadRequestsGetTheirCodes) {
  const std::string dir = temp_dir("bad");
  auto o = options(dir);
  o.store.hold_scene = kHeldScene;  // `slow` stays unsolved until it is cancelled
  o.limits.max_voxels = 100000;
  o.limits.max_image_pixels = 640 * 480;
  o.limits.max_frames = 2;
  server::Server server(o);
  ServiceClient c(client_for(server.port()));

  EXPECT_EQ(code_of([&] { c.get_volume("volumes/../../etc/passwd"); }), grpc::INVALID_ARGUMENT);
  EXPECT_NE(message_of([&] { c.get_volume("bogus"); }).find("name: must be volumes/"), std::string::npos);
  EXPECT_EQ(code_of([&] { c.get_volume("volumes/0123456789abcdef"); }), grpc::NOT_FOUND);
  EXPECT_EQ(code_of([&] { c.create_volume(v1::CreateVolumeRequest()); }), grpc::INVALID_ARGUMENT);

  std::string bad = data("small_coastal.yaml");
  bad.replace(bad.find("water: {preset: coastal}"), 24, "water: {absorption: 0.1, scattering: 0.2, phase: {type: henyey_greenstein, g: 1.2}}");
  const std::string msg = message_of([&] { c.create_volume(bad); });
  EXPECT_NE(msg.find("INVALID_ARGUMENT"), std::string::npos) << msg;
  EXPECT_NE(msg.find("water.phase.g: must be in (-1, 1), got 1.2"), std::string::npos) << msg;

  // The typed scene: the same rules, the same key paths.
  v1::CreateVolumeRequest typed;
  auto* s = typed.mutable_scene();
  s->mutable_domain()->mutable_size()->set_x(4);
  s->mutable_domain()->mutable_size()->set_y(4);
  s->mutable_domain()->mutable_size()->set_z(3);
  s->mutable_water()->set_preset("coastal");
  auto* l = s->add_lights()->mutable_spot();
  l->mutable_position()->set_z(2);
  l->mutable_direction()->set_z(-1);
  l->set_outer_deg(120);
  l->set_power_w(10);
  const std::string typed_msg = message_of([&] { c.create_volume(typed); });
  EXPECT_NE(typed_msg.find("lights[0].outer_deg"), std::string::npos) << typed_msg;
  l->set_outer_deg(60);
  l->set_mount(v1::LightMount(77));
  EXPECT_NE(message_of([&] { c.create_volume(typed); }).find("lights[0].mount: unknown enum value 77"),
            std::string::npos);

  v1::CreateVolumeRequest big;
  big.set_scene_yaml(data("small_coastal.yaml"));
  big.mutable_solver()->add_grid(64);
  EXPECT_EQ(code_of([&] { c.create_volume(big); }), grpc::RESOURCE_EXHAUSTED);

  // Render limits and a volume that is not solved yet.
  const std::string name = c.create_volume(data("small_coastal.yaml")).name();
  const std::string slow = c.create_volume(held_scene()).name();
  c.wait_solved(name);
  auto big_frames = render_request(name);
  EXPECT_EQ(code_of([&] { c.render_trajectory(big_frames, [](v1::RenderedFrame&) { return true; }); }),
            grpc::RESOURCE_EXHAUSTED)
      << "3 frames, limit 2";
  big_frames.set_max_frames(2);
  EXPECT_EQ(c.render_trajectory(big_frames, [](v1::RenderedFrame&) { return true; }), 2);
  auto huge = render_request(name);
  huge.set_render_yaml("camera: {width: 4000, height: 3000}\ntrajectory: {generator: {type: straight_pass, from: [-1, 0], to: [1, 0]}}\n");
  EXPECT_EQ(code_of([&] { c.render_trajectory(huge, [](v1::RenderedFrame&) { return true; }); }),
            grpc::RESOURCE_EXHAUSTED);
  auto bad_render = render_request(name);
  bad_render.set_render_yaml("camera: {widht: 10}\n");
  EXPECT_NE(message_of([&] { c.render_trajectory(bad_render, [](v1::RenderedFrame&) { return true; }); })
                .find("camera.widht: unknown key"),
            std::string::npos);
  EXPECT_EQ(code_of([&] { c.render_trajectory(render_request(slow), [](v1::RenderedFrame&) { return true; }); }),
            grpc::FAILED_PRECONDITION);
  const v1::Volume cancelled = c.cancel_volume(slow);
  EXPECT_EQ(code_of([&] { c.wait_solved(slow); }), grpc::FAILED_PRECONDITION);
  EXPECT_EQ(c.get_volume(slow).state(), v1::VOLUME_STATE_CANCELLED);

  // A deadline that passes mid-stream.
  ClientOptions hurried = client_for(server.port());
  hurried.stream_deadline_s = 0.001;
  ServiceClient h(hurried);
  // Within every limit, and two full-size frames take far longer than 1 ms,
  // so only the deadline can end this call (a request over a limit could be
  // refused before the deadline passes on a fast machine).
  auto slow_frames = render_request(name);
  slow_frames.set_max_frames(2);
  slow_frames.set_render_yaml(
      "camera: {width: 640, height: 480, fov_deg: 70, tilt_deg: 90}\n"
      "trajectory: {frame_rate: 1, generator: {type: straight_pass, from: [-1, 0], to: [1, 0], altitude: 1.5, speed: 1.0}}\n");
  EXPECT_EQ(code_of([&] { h.render_trajectory(slow_frames, [](v1::RenderedFrame&) { return true; }); }),
            grpc::DEADLINE_EXCEEDED);
  // Garbage where a scene should be never takes the server down.
  std::mt19937 rng(11);
  const std::string alphabet = "abcdefghijklmnopqrstuvwxyz_0123456789.-+eE:{}[],'\"&*!|>%@` \n\t#";
  for (int i = 0; i < 100; ++i) {
    std::string junk(std::size_t(rng() % 300), ' ');
    for (auto& ch : junk) ch = alphabet[rng() % alphabet.size()];
    EXPECT_EQ(code_of([&] { c.create_volume(junk); }), grpc::INVALID_ARGUMENT) << "case " << i << ": " << junk;
  }
  // Not UTF-8: gRPC itself refuses to decode the message.
  EXPECT_EQ(code_of([&] { c.create_volume(std::string("domain: \xff\xfe")); }), grpc::INTERNAL);
  EXPECT_TRUE(c.healthy());
  fs::remove_all(dir);
}

// Server reflection (what grpcurl and grpc_cli use) lists every service. Its
// .proto is not installed, so the messages are written and read on the wire:
// ServerReflectionRequest field 7 is list_services; the response's field 6 is
// a ListServiceResponse whose repeated field 1 is a ServiceResponse, name = 1.
std::set<std::string> reflected_services(int port) {
  grpc::GenericStub stub(grpc::CreateChannel("127.0.0.1:" + std::to_string(port), grpc::InsecureChannelCredentials()));
  grpc::ClientContext ctx;
  ctx.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(20));
  grpc::CompletionQueue cq;
  const auto call = stub.PrepareCall(&ctx, "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo", &cq);
  // Each step's completion, in order: tags 1, 2, ...
  std::intptr_t next = 0;
  auto done = [&] {
    void* tag = nullptr;
    bool ok = false;
    const bool got = cq.Next(&tag, &ok);
    return got && ok && reinterpret_cast<std::intptr_t>(tag) == ++next;
  };
  call->StartCall(reinterpret_cast<void*>(1));
  EXPECT_TRUE(done()) << "start";
  grpc::Slice request(std::string("\x3a\x01*", 3));  // field 7, length 1: list_services = "*"
  call->Write(grpc::ByteBuffer(&request, 1), reinterpret_cast<void*>(2));
  EXPECT_TRUE(done()) << "write";
  grpc::ByteBuffer reply;
  call->Read(&reply, reinterpret_cast<void*>(3));
  EXPECT_TRUE(done()) << "read";
  call->WritesDone(reinterpret_cast<void*>(4));
  EXPECT_TRUE(done()) << "writes done";
  grpc::Status status;
  call->Finish(&status, reinterpret_cast<void*>(5));
  EXPECT_TRUE(done()) << "finish";
  EXPECT_TRUE(status.ok()) << status.error_message();
  std::vector<grpc::Slice> slices;
  EXPECT_TRUE(reply.Dump(&slices).ok());
  std::string bytes;
  for (const auto& sl : slices) bytes.append(reinterpret_cast<const char*>(sl.begin()), sl.size());
  using google::protobuf::UnknownFieldSet;
  // The length-delimited fields numbered `number` of a message.
  auto fields = [](const std::string& message, int number) {
    std::vector<std::string> out;
    UnknownFieldSet set;
    if (!set.ParseFromString(message)) return out;
    for (int i = 0; i < set.field_count(); ++i)
      if (set.field(i).number() == number && set.field(i).type() == google::protobuf::UnknownField::TYPE_LENGTH_DELIMITED)
        out.push_back(set.field(i).length_delimited());
    return out;
  };
  std::set<std::string> names;
  for (const auto& list : fields(bytes, 6))
    for (const auto& service : fields(list, 1))
      for (const auto& name : fields(service, 1)) names.insert(name);
  return names;
}

TEST(Server, ReflectionListsEveryService) {
  const std::string dir = temp_dir("reflection");
  server::Server server(options(dir));
  const std::set<std::string> names = reflected_services(server.port());
  for (const char* service : {"murk.v1.VolumeService", "murk.v1.RenderService", "murk.v1.StatsService",
                              "grpc.health.v1.Health", "grpc.reflection.v1alpha.ServerReflection"})
    EXPECT_EQ(names.count(service), 1u) << service << " not among the " << names.size() << " services reflected";
  fs::remove_all(dir);
}

TEST(Server, CancelledStreamStopsRendering) {
  const std::string dir = temp_dir("cancel");
  server::Server server(options(dir));
  ServiceClient c(client_for(server.port()));
  const std::string name = c.create_volume(data("small_coastal.yaml")).name();
  c.wait_solved(name);
  auto r = render_request(name);
  r.set_render_yaml("camera: {width: 64, height: 48}\ntrajectory: {frame_rate: 50, generator: {type: straight_pass, "
                    "from: [-1.5, 0], to: [1.5, 0], altitude: 1.5, speed: 0.1}}\n");  // 1500 frames
  int got = 0;
  EXPECT_EQ(c.render_trajectory(r, [&](v1::RenderedFrame&) { return ++got < 3; }), 3);
  // The server frees a stream's slot only once its render job has stopped, so
  // no active stream means no more frames, however fast or slow this machine.
  const auto s1 = wait_until([&] { return c.stats(); }, [](const auto& s) { return s.active_streams() == 0; });
  ASSERT_EQ(s1.active_streams(), 0) << "the stream was not closed within the wait";
  const auto s2 = c.stats();
  EXPECT_EQ(s1.frames_rendered(), s2.frames_rendered()) << "rendering went on after the client cancelled";
  EXPECT_LE(s2.frames_rendered(), 3 + 3) << "at most the queued frames beyond those received";
  EXPECT_EQ(s2.active_streams(), 0);
  fs::remove_all(dir);
}

// Self-signed CA, server and client certificates, made with the openssl command.
struct Certs {
  std::string ca, server_cert, server_key, client_cert, client_key;
};
Certs make_certs(const std::string& dir) {
  const std::string cmd =
      "cd " + dir +
      " && (openssl req -x509 -newkey rsa:2048 -nodes -keyout ca.key -out ca.pem -days 2 -subj /CN=murk-test-ca"
      " && openssl req -newkey rsa:2048 -nodes -keyout server.key -out server.csr -subj /CN=localhost"
      " && printf 'subjectAltName=DNS:localhost,IP:127.0.0.1' > san.ext"
      " && openssl x509 -req -in server.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out server.pem -days 2 "
      "-extfile san.ext"
      " && openssl req -newkey rsa:2048 -nodes -keyout client.key -out client.csr -subj /CN=murk-client"
      " && openssl x509 -req -in client.csr -CA ca.pem -CAkey ca.key -CAcreateserial -out client.pem -days 2"
      ") > /dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return {};
  return {slurp(dir + "/ca.pem"), slurp(dir + "/server.pem"), slurp(dir + "/server.key"), slurp(dir + "/client.pem"),
          slurp(dir + "/client.key")};
}

TEST(Server, TlsWithClientCertificatesAndToken) {
  const std::string dir = temp_dir("tls");
  const Certs certs = make_certs(dir);
  ASSERT_FALSE(certs.ca.empty()) << "openssl could not make test certificates";
  auto o = options(dir + "/store");
  o.tls_cert_pem = certs.server_cert;
  o.tls_key_pem = certs.server_key;
  o.tls_client_ca_pem = certs.ca;
  o.token = "s3cret";
  server::Server server(o);
  ClientOptions co = client_for(server.port());
  co.root_ca_pem = certs.ca;
  co.client_cert_pem = certs.client_cert;
  co.client_key_pem = certs.client_key;
  co.tls_server_name = "localhost";
  co.retries = 0;
  co.token = "s3cret";
  EXPECT_EQ(code_of([&] { ServiceClient(co).stats(); }), grpc::OK);
  auto wrong = co;
  wrong.token = "guess";
  EXPECT_EQ(code_of([&] { ServiceClient(wrong).stats(); }), grpc::UNAUTHENTICATED);
  auto none = co;
  none.token.clear();
  EXPECT_EQ(code_of([&] { ServiceClient(none).stats(); }), grpc::UNAUTHENTICATED);
  auto no_cert = co;
  no_cert.client_cert_pem.clear();
  no_cert.client_key_pem.clear();
  EXPECT_EQ(code_of([&] { ServiceClient(no_cert).stats(); }), grpc::UNAVAILABLE) << "the handshake must fail";
  auto plain = client_for(server.port());
  plain.retries = 0;
  plain.token = "s3cret";
  EXPECT_EQ(code_of([&] { ServiceClient(plain).stats(); }), grpc::UNAVAILABLE);
  fs::remove_all(dir);
}

// A murk-server process, killed when the test ends however it ends.
class ServerProcess {
 public:
  // `env`: extra NAME=value entries beside this process's environment.
  ServerProcess(const std::string& dir, int port, const std::vector<std::string>& env = {}) {
    const std::string address = "127.0.0.1:" + std::to_string(port);
    std::vector<std::string> args{MURK_SERVER, "--address", address, "--data-dir", dir, "--quiet"};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::vector<std::string> extra = env;
    std::vector<char*> envp;
    for (char** e = environ; *e; ++e) envp.push_back(*e);
    for (auto& e : extra) envp.push_back(e.data());
    envp.push_back(nullptr);
    if (posix_spawn(&pid_, MURK_SERVER, nullptr, nullptr, argv.data(), envp.data()) != 0) pid_ = -1;
  }
  ~ServerProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;
  bool running() const { return pid_ > 0; }
  // Sends the signal and returns the exit status.
  int stop(int sig) {
    kill(pid_, sig);
    int status = -1;
    waitpid(pid_, &status, 0);
    pid_ = -1;
    return status;
  }

 private:
  pid_t pid_ = -1;
};

// True once something accepts TCP connections on the loopback port. A client
// made before that would sit out gRPC's reconnect backoff.
bool wait_listening(int port) {
  return wait_until(
      [&] {
        const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in a{};
        a.sin_family = AF_INET;
        a.sin_port = htons(static_cast<std::uint16_t>(port));
        a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        const bool ok = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
        ::close(fd);
        return ok;
      },
      [](bool ok) { return ok; });
}

int free_port() {
  // Any port in a quiet range, different per process.
  return 20000 + (::getpid() % 20000);
}

TEST(Server, KillDuringSolveLosesNothingAndResumes) {
  const std::string dir = temp_dir("kill");
  const int port = free_port();
  auto first = std::make_unique<ServerProcess>(dir, port, std::vector<std::string>{
                                                              std::string("MURK_TEST_HOLD_SCENE=") + kHeldScene});
  ASSERT_TRUE(first->running());
  ASSERT_TRUE(wait_listening(port));
  ClientOptions co = client_for(port);
  co.retries = 20;
  auto c1 = std::make_unique<ServiceClient>(co);
  ServiceClient* c = c1.get();
  const std::string small = c->create_volume(data("small_coastal.yaml")).name();
  c->wait_solved(small);
  const std::string held = c->create_volume(held_scene()).name();
  // The first server holds this solve after its first sweep: kill it there.
  const auto solving = wait_until([&] { return c->get_volume(held); },
                                  [](const v1::Volume& v) { return v.state() == v1::VOLUME_STATE_SOLVING; });
  ASSERT_EQ(solving.state(), v1::VOLUME_STATE_SOLVING) << v1::VolumeState_Name(solving.state());
  first->stop(SIGKILL);

  // The second server holds nothing, so the resumed solve runs to its end.
  ServerProcess second(dir, port);
  ASSERT_TRUE(second.running());
  ASSERT_TRUE(wait_listening(port));
  ServiceClient c2(co);
  c = &c2;
  EXPECT_EQ(c->get_volume(small).state(), v1::VOLUME_STATE_SOLVED) << "what was solved survives";
  const v1::Volume v = c->get_volume(held);
  EXPECT_TRUE(v.resumed()) << "the interrupted solve is resumed";
  // How far the resumed solve has got depends on the machine; each is legal.
  EXPECT_TRUE(v.state() == v1::VOLUME_STATE_QUEUED || v.state() == v1::VOLUME_STATE_SOLVING ||
              v.state() == v1::VOLUME_STATE_SOLVED)
      << v1::VolumeState_Name(v.state());
  const v1::Volume done = c->wait_solved(held);
  EXPECT_EQ(done.state(), v1::VOLUME_STATE_SOLVED);
  EXPECT_TRUE(done.resumed());
  v1::RenderFrameRequest frame;
  frame.set_name(held);
  frame.set_render_yaml(data("small_pass.render.yaml"));
  EXPECT_GT(c->render_frame(frame).image().data().size(), 0u) << "the resumed volume reads back whole";
  // SIGTERM: a graceful stop, exit status 0.
  const int status = second.stop(SIGTERM);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "status " << status;
  for (const auto& e : fs::directory_iterator(dir + "/volumes"))
    EXPECT_NE(e.path().extension(), ".tmp") << "no torn file is left where it could be served";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace murk
