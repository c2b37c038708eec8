// The lab's keys with the shading and the note each must give, and a map that cannot be read,
// one table that the window's test (tests/e2e, real X input) and the page's (tests/web, real
// DevTools input) both run: the two faces of the lab model must say the same (lab/lab_notes.h,
// lab/map_check.h, lab/key_bindings.h).
#pragma once

#include <string>
#include <vector>

namespace phonglab::test {

struct KeyNoteCase {
    const char* name;
    const char* scene;  // "": the chapter's scene; else a scene flag's value ("demo:guard")
    // Pressed in order after R (the chapter's defaults), as xdotool names them ("n", "2").
    std::vector<const char*> keys;
    // The shading as `describe` says it after (the status' "shading" on both faces).
    const char* shading;
    // The note after holds each of these and none of `noteHasNot` ("" in both: no note).
    std::vector<const char*> noteHas;
    const char* noteHasNot = "";
};

// Each in a 400x300 view, the panel hidden (the keys go to the view).
inline const std::vector<KeyNoteCase>& keyNoteCases() {
    static const std::vector<KeyNoteCase> cases = {
        {"N in the chapter's view changes nothing and offers its demo",
         "",
         {"n"},
         "phong, world space",
         {"N (the normal matrix) changes nothing here", "demo:normal-matrix"}},
        {"G in the chapter's view changes nothing and offers its demo",
         "",
         {"g"},
         "phong, world space",
         {"G (the specular guard) changes nothing here", "demo:guard"}},
        {"2, V and T: the shading they say, and no note",
         "",
         {"2", "v", "t"},
         "gouraud, view space, view ambient",
         {},
         "changes"},
        {"X's no-normal-matrix in the chapter's view changes nothing and offers the demo",
         "",
         {"x"},
         "phong, world space, mistake no-normal-matrix",
         {"X (the mistake no-normal-matrix) changes nothing here", "demo:normal-matrix"}},
        {"N switched back: its note goes", "", {"n", "n"}, "phong, world space", {}, "changes"},
        {"G in the guard's demo counts the pixels it changes",
         "demo:guard",
         {"g"},
         "phong, world space",
         {"G (the specular guard) changes ", " pixels of this view"},
         "nothing"},
    };
    return cases;
}

// A lighting map the face cannot read, set as material 0's specular map: the slot keeps what
// it had (none) and the map's problem names the material, the slot and the source.
inline constexpr const char* kUnreadableMap = "no-such-map.png";
inline const std::vector<std::string>& unreadableMapErrorHas() {
    static const std::vector<std::string> has = {"material 0's specular map", kUnreadableMap};
    return has;
}

}  // namespace phonglab::test
