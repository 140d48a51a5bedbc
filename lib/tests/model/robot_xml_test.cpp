// The XML robot format: the shipped models load with exactly the expected warnings, round trips
// are exact, and every kind of bad input gets a message naming file:line:column, link and law.
#include <catch2/catch.hpp>

#include "dynlab/model/model.hpp"
#include "dynlab/model/robot_file.hpp"
#include "dynlab/util/xml.hpp"
#include "test_support.hpp"

using namespace dynlab;

namespace {

std::string minimal(const std::string& link_body, const std::string& link_attrs = "joint=\"revolute\"") {
  return "<robot name=\"t\">\n  <link name=\"l1\" " + link_attrs + ">\n" + link_body +
         "\n  </link>\n</robot>\n";
}

std::string error_of(const std::string& text, bool strict = false) {
  try {
    parse_robot_xml(text, "test.xml", LoadOptions{strict, "", ""});
  } catch (const ModelError& e) {
    return e.what();
  }
  return "(no error)";
}

const char* dh = "    <dh convention=\"standard\" theta=\"0\" d=\"0\" a=\"1\" alpha=\"0\"/>";

}  // namespace

TEST_CASE("every shipped model loads and compiles", "[robot_xml]") {
  const auto names = shipped_models();
  REQUIRE(names.size() >= 4);
  for (const char* name : {"puma560", "puma560akb", "twolink", "stanford"}) {
    INFO(name);
    CHECK(std::find(names.begin(), names.end(), name) != names.end());
    const LoadedRobot loaded = load_robot(name);
    CHECK_NOTHROW(Model(loaded.robot));
  }
}

TEST_CASE("puma560 holds the parameters of the toolbox's mdl_puma560", "[robot_xml]") {
  const Robot& r = test::robot("puma560");
  REQUIRE(r.n() == 6);
  CHECK(r.links[0].dh.alpha == M_PI / 2);  // exactly pi/2, as the toolbox's model
  CHECK(r.links[2].dh.d == 0.15005);
  CHECK(r.links[1].dyn.m == 17.4);
  CHECK(r.links[2].dyn.I(1, 1) == 0.086);
  CHECK(r.links[0].dyn.Tc_pos == 0.395);
  CHECK(r.links[0].dyn.Tc_neg == -0.435);
  CHECK(r.links[0].dyn.G == -62.6111);
  CHECK(r.links[0].qlim->upper == Approx(2.792526803).epsilon(1e-9));
  CHECK(Model(r).total_mass() == Approx(23.45).epsilon(1e-12));
  REQUIRE(r.configuration("qn"));
  CHECK_CLOSE(r.configuration("qn")->transpose(), test::row({0, M_PI / 4, M_PI, 0, M_PI / 4, 0}),
              (test::Tolerance{1e-15, 0}));
}

TEST_CASE("the published Puma data gets exactly two warnings, errors with --strict", "[robot_xml]") {
  const LoadedRobot loaded = load_robot("puma560");
  REQUIRE(loaded.warnings.size() == 2);
  CHECK(loaded.warnings[0].link == "link1");
  CHECK_THAT(loaded.warnings[0].message, Catch::Contains("zero mass"));
  CHECK(loaded.warnings[1].link == "link3");
  CHECK_THAT(loaded.warnings[1].message, Catch::Contains("triangle inequality"));
  CHECK_THAT(loaded.warnings[1].message, Catch::Contains("0.0785 < 0.086"));
  CHECK_THAT(loaded.warnings[1].str(), Catch::Contains("puma560.xml:"));
  CHECK_THROWS_WITH(load_robot("puma560", LoadOptions{true, "", ""}),
                    Catch::Contains("link 'link1'") && Catch::Contains("--strict"));
}

TEST_CASE("load -> save -> load gives the identical robot", "[robot_xml]") {
  for (const char* name : {"puma560", "puma560akb", "twolink", "stanford"}) {
    INFO(name);
    const Robot& a = test::robot(name);
    const std::string xml = robot_to_xml(a);
    const Robot b = parse_robot_xml(xml, "saved.xml").robot;
    CHECK(robot_to_xml(b) == xml);
    REQUIRE(b.n() == a.n());
    CHECK(b.base.R == a.base.R);
    for (int i = 0; i < a.n(); ++i) {
      const Link &la = a.links[static_cast<std::size_t>(i)], &lb = b.links[static_cast<std::size_t>(i)];
      CHECK(la.dh.alpha == lb.dh.alpha);
      CHECK(la.dh.theta == lb.dh.theta);
      CHECK(la.dyn.I == lb.dyn.I);
      CHECK(la.dyn.r == lb.dyn.r);
      CHECK(la.dyn.G == lb.dyn.G);
      CHECK(la.qlim.has_value() == lb.qlim.has_value());
    }
    REQUIRE(b.configurations.size() == a.configurations.size());
    for (std::size_t k = 0; k < a.configurations.size(); ++k)
      CHECK(b.configurations[k].title == a.configurations[k].title);
    CHECK(b.title == a.title);
  }
}

TEST_CASE("the display name is the model's title, else its name", "[robot_xml][title]") {
  CHECK(test::robot("puma560").display_name() == "Puma 560");
  CHECK(test::robot("puma560").name == "puma560");
  const Robot untitled = parse_robot_xml(minimal(dh), "test.xml").robot;
  CHECK(untitled.title.empty());
  CHECK(untitled.display_name() == "t");
  const std::string titled = "<robot name=\"t\" title=\"Test arm Ω\">\n  <link name=\"l1\" joint=\"revolute\">\n" +
                             std::string(dh) + "\n  </link>\n</robot>\n";
  const Robot r = parse_robot_xml(titled, "test.xml").robot;
  CHECK(r.display_name() == "Test arm Ω");
  CHECK(parse_robot_xml(robot_to_xml(r), "saved.xml").robot.title == "Test arm Ω");
}

TEST_CASE("a malformed display name is refused with file:line:column", "[robot_xml][title][errors]") {
  const auto with_title = [](const std::string& title) {
    return "<?xml version=\"1.0\"?>\n  <robot name=\"t\" title=\"" + title +
           "\">\n  <link name=\"l1\" joint=\"revolute\">\n" + std::string(dh) + "\n  </link>\n</robot>\n";
  };
  CHECK_THAT(error_of(with_title("")), Catch::StartsWith("test.xml:2:4:") && Catch::Contains("display name"));
  CHECK_THAT(error_of(with_title(" Puma")), Catch::StartsWith("test.xml:2:4:") && Catch::Contains("space"));
  CHECK_THAT(error_of(with_title("Puma&#127;560")), Catch::StartsWith("test.xml:2:4:") && Catch::Contains("control"));
  CHECK_THAT(error_of(with_title("&lt;b&gt;Puma")), Catch::StartsWith("test.xml:2:4:") && Catch::Contains("markup"));
  CHECK_THAT(error_of(with_title(std::string(61, 'x'))), Catch::StartsWith("test.xml:2:4:") && Catch::Contains("60 bytes"));
  CHECK_THAT(error_of(with_title(std::string(60, 'x'))), Catch::Equals("(no error)"));
}

TEST_CASE("a named configuration's words are its title, read and written", "[robot_xml][title]") {
  // The shipped models' poses carry their words in the model file, beside their angles.
  for (const std::string& name : shipped_models())
    for (const NamedConfiguration& c : load_robot(name).robot.configurations) {
      INFO(name << " " << c.name);
      CHECK_FALSE(c.title.empty());
    }
  CHECK(test::robot("puma560").configurations.at(1).title == "ready, arm up");
  const std::string text = "<robot name=\"t\">\n  <link name=\"l1\" joint=\"revolute\">\n" + std::string(dh) +
                           "\n  </link>\n  <configuration name=\"qa\" q=\"0\" title=\"up, Ω\"/>\n"
                           "  <configuration name=\"qb\" q=\"1\"/>\n</robot>\n";
  const Robot r = parse_robot_xml(text, "test.xml").robot;
  REQUIRE(r.configurations.size() == 2);
  CHECK(r.configurations[0].title == "up, Ω");
  CHECK(r.configurations[1].title.empty());
  const Robot back = parse_robot_xml(robot_to_xml(r), "saved.xml").robot;
  CHECK(back.configurations[0].title == "up, Ω");
  CHECK(back.configurations[1].title.empty());
  CHECK(robot_to_xml(r).find("title=\"\"") == std::string::npos);
}

TEST_CASE("a malformed configuration title is refused with file:line:column", "[robot_xml][title][errors]") {
  const auto with_title = [](const std::string& title) {
    return "<robot name=\"t\">\n  <link name=\"l1\" joint=\"revolute\">\n" + std::string(dh) +
           "\n  </link>\n    <configuration name=\"qa\" q=\"0\" title=\"" + title + "\"/>\n</robot>\n";
  };
  // <configuration> opens on line 5, column 6.
  CHECK_THAT(error_of(with_title("")), Catch::StartsWith("test.xml:5:6:") && Catch::Contains("pose in words"));
  CHECK_THAT(error_of(with_title("up ")), Catch::StartsWith("test.xml:5:6:") && Catch::Contains("space"));
  CHECK_THAT(error_of(with_title("up&#10;down")), Catch::StartsWith("test.xml:5:6:") && Catch::Contains("control"));
  CHECK_THAT(error_of(with_title("&lt;i&gt;up")), Catch::StartsWith("test.xml:5:6:") && Catch::Contains("markup"));
  CHECK_THAT(error_of(with_title(std::string(61, 'x'))), Catch::StartsWith("test.xml:5:6:") && Catch::Contains("60 bytes"));
  CHECK_THAT(error_of(with_title(std::string(60, 'x'))), Catch::Equals("(no error)"));
  CHECK_THAT(error_of("<robot name=\"t\">\n  <link name=\"l1\" joint=\"revolute\">\n" + std::string(dh) +
                      "\n  </link>\n  <configuration name=\"qa\" q=\"0\" words=\"up\"/>\n</robot>\n"),
             Catch::StartsWith("test.xml:5:4:"));
}

TEST_CASE("every valid number format is read", "[robot_xml]") {
  const Robot r = parse_robot_xml(
      minimal("    <dh convention=\"standard\" theta=\"0\" d=\".2\" a=\"18.5e-3\" alpha=\"-pi/2\"/>\n"
              "    <dynamics m=\"+1\" r=\"  0.1   -2E-1\t 3 \"/>"),
      "t.xml").robot;
  CHECK(r.links[0].dh.d == 0.2);
  CHECK(r.links[0].dh.a == 18.5e-3);
  CHECK(r.links[0].dh.alpha == -M_PI / 2);
  CHECK(r.links[0].dyn.m == 1.0);
  CHECK(r.links[0].dyn.r == Vec3(0.1, -0.2, 3));
}

TEST_CASE("products of inertia follow the lecture's sign convention", "[robot_xml]") {
  const Robot r = parse_robot_xml(
      minimal(std::string(dh) + "\n    <dynamics m=\"1\"><inertia Ixx=\"2\" Iyy=\"2\" Izz=\"2\" Ixy=\"0.1\" "
                                "Iyz=\"0.2\" Ixz=\"0.3\"/></dynamics>"),
      "t.xml").robot;
  CHECK(r.links[0].dyn.I(0, 1) == -0.1);
  CHECK(r.links[0].dyn.I(1, 2) == -0.2);
  CHECK(r.links[0].dyn.I(2, 0) == -0.3);
}

TEST_CASE("malformed XML names file:line:column", "[robot_xml][errors]") {
  const std::string e = error_of("<robot name=\"t\">\n  <link name=\"a\" joint=\"revolute\">\n  </robot>\n");
  CHECK_THAT(e, Catch::StartsWith("test.xml:3:"));
  CHECK_THAT(e, Catch::Contains("malformed XML"));
}

TEST_CASE("columns count characters, not bytes, in every XML reader", "[robot_xml][errors]") {
  // "Ωmega" is 6 bytes but 5 characters: the <colour> after it on the same line is at column 23.
  const std::string text = "<robot name=\"Ωmega\"> <colour/>\n</robot>\n";
  CHECK_THAT(error_of(text), Catch::StartsWith("test.xml:1:23:"));
  CHECK(dynlab::text_position("aé\nΩx", 6).line == 2);
  CHECK(dynlab::text_position("aé\nΩx", 6).column == 2);  // after the Ω, before the x
  CHECK(dynlab::text_position("aé", 3).column == 3);
  CHECK(dynlab::where("f.xml", "ab", 1) == "f.xml:1:2");
  pugi::xml_document doc;
  CHECK_THROWS_WITH(dynlab::parse_xml(doc, "<a>é<b></a>", "f.xml"),
                    Catch::StartsWith("f.xml:1:") && Catch::Contains("error: malformed XML"));
}

TEST_CASE("unknown and missing elements are errors with their place", "[robot_xml][errors]") {
  CHECK_THAT(error_of(minimal(std::string(dh) + "\n    <colour/>")),
             Catch::StartsWith("test.xml:4:") && Catch::Contains("unknown element <colour>"));
  CHECK_THAT(error_of(minimal("    <dynamics m=\"1\"/>")),
             Catch::StartsWith("test.xml:2:") && Catch::Contains("kinematics is missing"));
  CHECK_THAT(error_of(minimal(dh, "joint=\"hinge\"")), Catch::Contains("revolute"));
  CHECK_THAT(error_of(minimal(std::string(dh) + "\n    <dynamics mass=\"1\"/>")),
             Catch::Contains("unknown attribute 'mass'"));
  CHECK_THAT(error_of("<robt/>"), Catch::Contains("root element must be <robot>"));
  CHECK_THAT(error_of("<robot name=\"t\"/>"), Catch::Contains("no <link>"));
}

TEST_CASE("non-physical models name the link and the law", "[robot_xml][errors]") {
  CHECK_THAT(error_of(minimal(std::string(dh) + "\n    <dynamics m=\"-2\"/>")),
             Catch::StartsWith("test.xml:2:") && Catch::Contains("link 'l1'") &&
                 Catch::Contains("negative mass"));
  CHECK_THAT(error_of(minimal(std::string(dh) +
                              "\n    <dynamics m=\"1\"><inertia Ixx=\"1\" Iyy=\"1\" Izz=\"-1\"/></dynamics>")),
             Catch::Contains("link 'l1'") && Catch::Contains("not positive semi-definite"));
  CHECK_THAT(error_of(minimal(std::string(dh) + "\n    <limits lower=\"1\" upper=\"-1\"/>")),
             Catch::Contains("link 'l1'") && Catch::Contains("lower 1 > upper -1"));
  CHECK_THAT(error_of(minimal(std::string(dh) +
                              "\n    <dynamics m=\"1\"><inertia Ixx=\"1\" Iyy=\"1\" Izz=\"3\"/></dynamics>"),
                      true),
             Catch::Contains("triangle inequality"));
}

TEST_CASE("non-finite numbers are refused", "[robot_xml][errors]") {
  for (const char* bad : {"nan", "inf", "-inf", "1e999", "0x10", "1.0.0", "pi/0", "two"}) {
    INFO(bad);
    CHECK_THAT(error_of(minimal(std::string("    <dh convention=\"standard\" theta=\"0\" d=\"") + bad +
                                "\" a=\"1\" alpha=\"0\"/>")),
               Catch::Contains("not a list of finite numbers"));
  }
}

TEST_CASE("validate() catches what no file can express", "[robot_xml][errors]") {
  Robot r = test::robot("twolink");
  r.links[1].dyn.I << 1, 0.5, 0, 0, 1, 0, 0, 0, 1;
  auto found = validate(r);
  REQUIRE(!found.empty());
  CHECK(found[0].link == "link2");
  CHECK_THAT(found[0].message, Catch::Contains("not symmetric"));
  r = test::robot("twolink");
  r.links[0].dyn.m = std::nan("");
  CHECK_THROWS_WITH(Model(r), Catch::Contains("link 'link1'") && Catch::Contains("not a finite number"));
  r = test::robot("twolink");
  r.links.clear();
  CHECK_THROWS_WITH(Model(r), Catch::Contains("no links"));
}

TEST_CASE("unknown robots and unreadable files are clear errors", "[robot_xml][errors]") {
  CHECK_THROWS_WITH(load_robot("puma561"), Catch::Contains("unknown robot 'puma561'") &&
                                               Catch::Contains("puma560"));
  CHECK_THROWS_WITH(load_robot("/nonexistent/robot.xml"),
                    Catch::Contains("/nonexistent/robot.xml") && Catch::Contains("cannot read"));
}

TEST_CASE("payload replaces the last link's mass and COM", "[robot_xml]") {
  const Robot loaded = with_payload(test::robot("puma560"), 2.5, Vec3(0, 0, 0.1));
  CHECK(loaded.links[5].dyn.m == 2.5);
  CHECK(loaded.links[5].dyn.r == Vec3(0, 0, 0.1));
  CHECK(loaded.links[5].dyn.I == test::robot("puma560").links[5].dyn.I);
  CHECK(Model(loaded).total_mass() == Approx(25.86).epsilon(1e-12));
}

TEST_CASE("finite numbers beyond a manipulator's range are refused where they stand", "[robot_xml][errors]") {
  CHECK_THAT(error_of(minimal("    <dh convention=\"standard\" theta=\"0\" d=\"0\" a=\"1e300\" alpha=\"0\"/>")),
             Catch::StartsWith("test.xml:2:") && Catch::Contains("link 'l1'") &&
                 Catch::Contains("a = 1e+300") && Catch::Contains("physical range"));
  CHECK_THAT(error_of(minimal(std::string(dh) + "\n    <dynamics m=\"2e6\"/>")),
             Catch::StartsWith("test.xml:2:") && Catch::Contains("mass m = 2e+06"));
  CHECK_THAT(error_of(minimal(std::string(dh) + "\n    <dynamics m=\"1e6\"/>")), Catch::Equals("(no error)"));
  CHECK_THROWS_WITH(Model(with_payload(test::robot("twolink"), 1e300, Vec3::Zero())),
                    Catch::Contains("mass m = 1e+300"));
  Robot r = test::robot("twolink");
  r.gravity = Vec3(0, 0, -1e308);
  CHECK_THROWS_WITH(Model(r), Catch::Contains("gravity = 1e+308"));
}

TEST_CASE("a second <dh>, a missing DH parameter and an unknown version are refused where they stand", "[robot_xml][errors]") {
  CHECK_THAT(error_of(minimal(std::string(dh) + "\n" + dh)),
             Catch::StartsWith("test.xml:4:6:") && Catch::Contains("a second <dh> in <link>"));
  CHECK_THAT(error_of(minimal(std::string(dh) + "\n    <dynamics m=\"1\"/>\n    <dynamics m=\"2\"/>")),
             Catch::StartsWith("test.xml:5:") && Catch::Contains("a second <dynamics>"));
  CHECK_THAT(error_of(minimal("    <dh convention=\"standard\" theta=\"0\" d=\"0\" alpha=\"0\"/>")),
             Catch::StartsWith("test.xml:3:6:") && Catch::Contains("<dh> needs the attribute 'a'"));
  CHECK_THAT(error_of(minimal("    <dh convention=\"standard\" theta=\"0\" a=\"1\" alpha=\"0\"/>")),
             Catch::Contains("<dh> needs the attribute 'd'"));
  const std::string two = "<robot name=\"t\" format=\"dynlab-robot\" version=\"2\">" + minimal(dh).substr(16);
  CHECK_THAT(error_of(two), Catch::StartsWith("test.xml:1:2:") && Catch::Contains("version=\"2\""));
  const std::string other = "<robot name=\"t\" format=\"sdf\">" + minimal(dh).substr(16);
  CHECK_THAT(error_of(other), Catch::Contains("format=\"sdf\""));
  const std::string one = "<robot name=\"t\" format=\"dynlab-robot\" version=\"1\">" + minimal(dh).substr(16);
  CHECK(error_of(one) == "(no error)");
  // Links and configurations repeat by design (every shipped model has several of each).
  std::string two_links = minimal(dh);
  two_links.insert(two_links.rfind("</robot>"), std::string("  <link name=\"l2\" joint=\"revolute\">\n") + dh + "\n  </link>\n");
  CHECK(error_of(two_links) == "(no error)");
}
