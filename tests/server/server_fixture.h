// A gallery server for the API tests: a fresh SQLite store in a temporary folder, two users,
// a hand-driven clock for the rate limits, served on a loopback port by a thread of its own;
// and the random effect files the tests publish.
#pragma once

#include <httplib.h>

#include <atomic>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "gallery/repository.h"
#include "server/server.h"

namespace neatfx::server::testing {

/// An effect file's text: a random effect of the editor's reset (seed picks it).
std::string effect_file(uint64_t seed);

class ServerTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    /// Changes the server's options before it starts (the defaults: 8 threads, small previews).
    virtual void configure(ServerOptions&) {}

    /// POST /api/effects with `token` ("" = no Authorization header).
    httplib::Result post(const std::string& body, const std::string& query, const std::string& token);
    /// Publishes and returns the new id (fails the test if not 201).
    std::string publish(const std::string& body, const std::string& title = "t", const std::string& parents = "");

    std::filesystem::path dir_;
    std::unique_ptr<gallery::Repository> store_;
    std::string ada_, bob_;
    std::atomic<double> clock_{1000.0};
    std::unique_ptr<GalleryServer> server_;
    std::thread serving_;
    int port_ = 0;
    std::unique_ptr<httplib::Client> client_;
};

}  // namespace neatfx::server::testing
