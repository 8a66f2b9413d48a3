#include "ov9d/io/bop_json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>

#include "io_test_util.h"
#include "ov9d/core/error.h"

namespace ov9d {
namespace {

using io_test::folder_entries;
using io_test::get_file;
using io_test::put_file;
using io_test::TempDir;

// Expected strings are Python 3's repr / json.dumps output, pasted.
TEST(BopJson, PythonFloatReprMatchesPython) {
    const std::pair<double, const char*> cases[] = {
        {0.1, "0.1"},
        {1e-05, "1e-05"},
        {1e22, "1e+22"},
        {100.0, "100.0"},
        {1234567890123456.0, "1234567890123456.0"},
        {1e16, "1e+16"},
        {0.00012, "0.00012"},
        {-2.5e-05, "-2.5e-05"},
        {5e-324, "5e-324"},
        {1.7976931348623157e308, "1.7976931348623157e+308"},
        {0.0, "0.0"},
        {-0.0, "-0.0"},
        {1.0, "1.0"},
        {0.0001, "0.0001"},
        {9.999999999999999e-05, "9.999999999999999e-05"},
        {123456789012345.0, "123456789012345.0"},
        {1e15, "1000000000000000.0"},
        {12345678901234567.0, "1.2345678901234568e+16"},
        {9007199254740993.0, "9007199254740992.0"},
        {1.5e-07, "1.5e-07"},
        {1e-07, "1e-07"},
        {1e100, "1e+100"},
        {2.2250738585072014e-308, "2.2250738585072014e-308"},
        {0.1 + 0.2, "0.30000000000000004"},
        {1.0 / 3.0, "0.3333333333333333"},
        {0.001, "0.001"},
        {-1.5, "-1.5"},
        {123.456, "123.456"},
        {65535.0, "65535.0"},
        {1e21, "1e+21"},
    };
    for (const auto& [x, expected] : cases) EXPECT_EQ(python_float_repr(x), expected) << expected;
    EXPECT_EQ(python_float_repr(std::numeric_limits<double>::quiet_NaN()), "nan");
    EXPECT_EQ(python_float_repr(-std::numeric_limits<double>::infinity()), "-inf");
}

TEST(BopJson, DumpPythonJsonSortsKeysAndUsesPythonSeparators) {
    Json j = Json::object();
    j["b"] = Json::array({1, 2.0, "x"});
    j["a"] = Json::object({{"z", nullptr}, {"y", true}});
    j["c"] = Json::array();
    j["d"] = Json::object();
    EXPECT_EQ(dump_python_json(j),
              R"({"a": {"y": true, "z": null}, "b": [1, 2.0, "x"], "c": [], "d": {}})");

    // Python sorts keys by code point: upper case, '_', lower case, then non-ASCII.
    const Json keys = Json::parse(R"({"Z":1,"a":2,"_":3,"B":4,"é":5,"aa":6,"a b":7})");
    EXPECT_EQ(dump_python_json(keys),
              R"({"B": 4, "Z": 1, "_": 3, "a": 2, "a b": 7, "aa": 6, "\u00e9": 5})");
}

TEST(BopJson, DumpPythonJsonEscapesLikeEnsureAscii) {
    const Json strings = Json::array(
        {"é", "😀", "\x01", "\x7f", "q\"b\\n\n\r\t\b\f/", "\x1f", "日本", std::string("\0", 1)});
    EXPECT_EQ(dump_python_json(strings),
              R"(["\u00e9", "\ud83d\ude00", "\u0001", "\u007f", "q\"b\\n\n\r\t\b\f/", "\u001f", )"
              R"("\u65e5\u672c", "\u0000"])");
    EXPECT_EQ(dump_python_json(Json("é")), "\"\\u00e9\"");
    EXPECT_THROW(dump_python_json(Json(std::string("\xff\xfe"))), Error);      // not UTF-8
    EXPECT_THROW(dump_python_json(Json(std::string("\xed\xa0\x80"))), Error);  // a surrogate
}

TEST(BopJson, KeepsIntegersAndFloatsApart) {
    const Json j = parse_json(
        "[1, 1.0, -0, -0.0, 1e2, 1E-7, 18446744073709551615, -9223372036854775808]", "t");
    EXPECT_EQ(dump_python_json(j),
              "[1, 1.0, 0, -0.0, 100.0, 1e-07, 18446744073709551615, -9223372036854775808]");
}

TEST(BopJson, DumpBopJsonOneEntryPerLineNumericKeyOrder) {
    Json j = Json::object();
    for (int id : {10, 2, 0, 11, 1})
        j[std::to_string(id)] = Json::array({Json::object({{"obj_id", id}})});
    EXPECT_EQ(dump_bop_json(j),
              "{\n"
              "  \"0\": [{\"obj_id\": 0}],\n"
              "  \"1\": [{\"obj_id\": 1}],\n"
              "  \"2\": [{\"obj_id\": 2}],\n"
              "  \"10\": [{\"obj_id\": 10}],\n"
              "  \"11\": [{\"obj_id\": 11}]\n"
              "}");
    // bop_toolkit: save_json({10: 1, 2: [0.5], -3: None})
    EXPECT_EQ(dump_bop_json(Json::parse(R"({"10": 1, "2": [0.5], "-3": null})")),
              "{\n  \"-3\": null,\n  \"2\": [0.5],\n  \"10\": 1\n}");
    // Any non-integer key (or a non-canonical one like "01") makes the order lexicographic.
    EXPECT_EQ(dump_bop_json(Json::parse(R"({"10": 1, "2": 2, "a": 3})")),
              "{\n  \"10\": 1,\n  \"2\": 2,\n  \"a\": 3\n}");
    EXPECT_EQ(dump_bop_json(Json::parse(R"({"10": 1, "2": 2, "01": 3})")),
              "{\n  \"01\": 3,\n  \"10\": 1,\n  \"2\": 2\n}");
}

TEST(BopJson, DumpBopJsonCameraListsScalarsAndEmpties) {
    const Json camera = Json::parse(
        R"({"width": 640, "fx": 1066.778, "cy": 241.3109, "height": 480, "cx": 312.9869,
            "fy": 1067.487, "depth_scale": 0.1})");
    EXPECT_EQ(dump_bop_json(camera),
              "{\n"
              "  \"cx\": 312.9869,\n"
              "  \"cy\": 241.3109,\n"
              "  \"depth_scale\": 0.1,\n"
              "  \"fx\": 1066.778,\n"
              "  \"fy\": 1067.487,\n"
              "  \"height\": 480,\n"
              "  \"width\": 640\n"
              "}");
    EXPECT_EQ(dump_bop_json(Json::object()), "{\n}");
    EXPECT_EQ(dump_bop_json(Json::array()), "[\n]");
    EXPECT_EQ(dump_bop_json(Json::parse(R"([1, {"b": 1, "a": []}])")),
              "[\n  1,\n  {\"a\": [], \"b\": 1}\n]");
    EXPECT_EQ(dump_bop_json(Json(3.5)), "3.5");
    // Top-level keys are written unescaped, as bop_toolkit's str.format does; nested ones are
    // escaped by json.dumps. A quote would break the file, so that one is escaped.
    EXPECT_EQ(dump_bop_json(Json::parse(R"({"é": {"é": 1}})")), "{\n  \"é\": {\"\\u00e9\": 1}\n}");
    EXPECT_EQ(dump_bop_json(Json::parse(R"({"a\"b": 1})")), "{\n  \"a\\\"b\": 1\n}");
}

TEST(BopJson, NonFiniteNumbersAreNotWritten) {
    TempDir dir;
    const std::string path = dir / "bad.json";
    Json j = Json::object({{"0", std::nan("")}});
    try {
        write_bop_json(path, j);
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), path);
        EXPECT_EQ(e.reason(), "cannot write the non-finite number nan");
    }
    EXPECT_TRUE(folder_entries(dir.path()).empty());
}

TEST(BopJson, WriteAndReadBack) {
    TempDir dir;
    const std::string path = dir / "scene_gt.json";
    const std::string text =
        "{\n  \"0\": [{\"cam_t_m2c\": [-12.5, 3.25, 800.0], \"obj_id\": 1}],\n  \"2\": [],\n"
        "  \"10\": [{\"cam_t_m2c\": [1e-05, 0.0, 1e+16], \"obj_id\": 3}]\n}";
    write_bop_json(path, parse_json(text, "literal"));
    EXPECT_EQ(get_file(path), text);
    const Json back = read_json(path);
    EXPECT_EQ(back["10"][0]["cam_t_m2c"][2].get<double>(), 1e16);
    EXPECT_TRUE(back["0"][0]["obj_id"].is_number_integer());
    EXPECT_EQ(folder_entries(dir.path()), std::vector<std::string>{"scene_gt.json"});
}

// The reason of the Error that parse_json throws for `text`.
std::string parse_failure(const std::string& text) {
    try {
        parse_json(text, "x.json");
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), "x.json");
        return e.reason();
    }
    ADD_FAILURE() << "parsed: " << text;
    return "";
}

TEST(BopJson, ParseErrorsSayLineAndColumn) {
    EXPECT_EQ(parse_failure("{\"a\": [1,\n 2, x]}"),
              "invalid JSON at line 2, column 5: syntax error while parsing value - invalid "
              "literal; last read: '2, x'");
    EXPECT_EQ(parse_failure("{\"a\": [1,\n 2"),
              "invalid JSON at line 2, column 3: truncated: syntax error while parsing array - "
              "unexpected end of input; expected ']'");
    EXPECT_EQ(parse_failure("{\"a\": NaN}"),
              "invalid JSON at line 1, column 7: NaN and Infinity are not JSON numbers");
    EXPECT_EQ(parse_failure("[\n1,\n-Infinity]"),
              "invalid JSON at line 3, column 2: NaN and Infinity are not JSON numbers");
    EXPECT_EQ(parse_failure("{\"s\": \"1e400\",\n \"x\": 1e400}"),
              "invalid JSON at line 2, column 7: the number 1e400 is too large for a double");
    EXPECT_EQ(parse_failure(""), "empty file");
    EXPECT_EQ(parse_failure(" \n\t"), "empty file (only white space)");
    EXPECT_NE(parse_failure("[1] [2]").find("line 1, column 5"), std::string::npos);
    EXPECT_NE(parse_failure("\"\xff\"").find("invalid JSON at line 1, column 2"),
              std::string::npos);
}

TEST(BopJson, DeepNestingIsRejectedNotACrash) {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    EXPECT_EQ(parse_failure(deep),
              "invalid JSON at line 1, column 513: nested more than 512 levels deep");
    // Brackets inside strings do not count.
    const std::string in_string = "[\"" + std::string(1000, '[') + "\"]";
    EXPECT_EQ(parse_json(in_string, "s")[0].get<std::string>().size(), 1000u);
    const std::string ok = std::string(512, '[') + std::string(512, ']');
    EXPECT_NO_THROW(dump_python_json(parse_json(ok, "ok")));
}

TEST(BopJson, ReadJsonNamesTheFile) {
    TempDir dir;
    put_file(dir / "truncated.json", "{\n  \"0\": [{\"obj_id\": 1}],\n  \"1\": [{\"obj_");
    try {
        read_json(dir / "truncated.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "truncated.json");
        EXPECT_EQ(e.reason().rfind("invalid JSON at line 3, column 15: truncated", 0), 0u)
            << e.reason();
    }
    put_file(dir / "empty.json", "");
    try {
        read_json(dir / "empty.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), dir / "empty.json" + ": empty file");
    }
    try {
        read_json(dir / "missing.json");
        FAIL();
    } catch (const Error& e) {
        EXPECT_EQ(e.file(), dir / "missing.json");
        EXPECT_EQ(e.reason(), "cannot read: No such file or directory");
    }
}

}  // namespace
}  // namespace ov9d
