// What the C API's tests share, through the public header only: an effect's file text.
#pragma once

#include <gtest/gtest.h>

#include <neatfx/neatfx.h>

#include <string>

/// The effect as nfx_effect_save_memory writes it.
inline std::string to_text(const nfx_effect* e) {
    size_t len = 0;
    EXPECT_EQ(nfx_effect_save_memory(e, nullptr, 0, &len, nullptr, 0), NFX_OK);
    std::string text(len + 1, '\0');
    EXPECT_EQ(nfx_effect_save_memory(e, text.data(), text.size(), &len, nullptr, 0), NFX_OK);
    text.resize(len);
    return text;
}
