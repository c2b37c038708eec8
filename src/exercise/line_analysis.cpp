// The probes, the match of each traced value to the chapter's quantities, and the data flow
// that finds the first wrong line.
#include "exercise/line_analysis.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>

#include <glm/matrix.hpp>

#include "exercise/chapter_quantities.h"
#include "exercise/expected_scene.h"
#include "reference/reference_check.h"
#include "reference/reference_renderer.h"
#include "render/render_image.h"

namespace phonglab {

namespace {

// A traced value's identity over the points: its stage, site and occurrence.
struct Key {
    int stage;  // 0 vertex, 1 fragment
    int site;
    int occurrence;
    auto operator<=>(const Key&) const = default;
};

float maxAbs(const std::vector<float>& v) {
    float m = 0.0f;
    for (float x : v) m = std::max(m, std::fabs(x));
    return m;
}
// How close a traced value must be to a quantity: the GL and the reference's ledgers agree to
// 1e-4 (tests/gl/es_context_test.cpp); a learner's equivalent formula (normalize before or
// after negating, FragPos through view and back) moves the last digits a little more.
bool near(const std::vector<float>& v, const std::vector<float>& q, float tolerance) {
    if (v.size() != q.size()) return false;
    const float tol = tolerance * std::max(1.0f, maxAbs(q));
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (!(std::fabs(v[i] - q[i]) <= tol)) return false;
    }
    return true;
}

// A vec4 with w = 1 at every point stands for its xyz (a position made a point).
std::vector<float> asPoint(const std::vector<float>& v) {
    if (v.size() == 4 && std::fabs(v[3] - 1.0f) < 1e-4f) return {v[0], v[1], v[2]};
    return v;
}

struct Fit {
    const QuantityRow* row = nullptr;
    bool view = false;
    float k = 1.0f;          // a scale's factor, a power's exponent
    bool perVertex = false;  // computed at the corners and interpolated
};

// v = a A + d D + s S + W (q: A, D, S, W one after the other): a, d and s by least squares,
// each >= 0, then every point near.
std::optional<Fit> fitTerms(Fit f, const std::vector<std::vector<float>>& q,
                            const std::vector<std::vector<float>>& v, float tol, bool specularDue) {
    double m[3][3] = {}, b[3] = {};
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::size_t n = v[i].size();
        for (std::size_t c = 0; c < n; ++c) {
            const double y = double(v[i][c]) - q[i][3 * n + c];
            for (int r = 0; r < 3; ++r) {
                b[r] += q[i][r * n + c] * y;
                for (int k = 0; k < 3; ++k) m[r][k] += double(q[i][r * n + c]) * q[i][k * n + c];
            }
        }
    }
    // Gaussian elimination; a term none of the points has (no highlight anywhere) is 0.
    double k[3] = {0, 0, 0};
    int order[3] = {0, 1, 2};
    for (int col = 0; col < 3; ++col) {
        int best = col;
        for (int r = col + 1; r < 3; ++r) {
            if (std::fabs(m[order[r]][col]) > std::fabs(m[order[best]][col])) best = r;
        }
        std::swap(order[col], order[best]);
        const int pr = order[col];
        if (std::fabs(m[pr][col]) < 1e-12) continue;
        for (int r = col + 1; r < 3; ++r) {
            const int rr = order[r];
            const double factor = m[rr][col] / m[pr][col];
            for (int c = col; c < 3; ++c) m[rr][c] -= factor * m[pr][c];
            b[rr] -= factor * b[pr];
        }
    }
    for (int col = 2; col >= 0; --col) {
        const int pr = order[col];
        if (std::fabs(m[pr][col]) < 1e-12) continue;
        double sum = b[pr];
        for (int c = col + 1; c < 3; ++c) sum -= m[pr][c] * k[c];
        k[col] = sum / m[pr][col];
    }
    // Each term the exercise has is there (a colour without its highlight is not the colour at
    // a specular strength of 0 when the highlight went wrong upstream); one it lacks is not.
    if (k[0] < 1e-3 || k[1] < 1e-3 || (specularDue ? k[2] < 1e-3 : std::fabs(k[2]) > 1e-3)) {
        return std::nullopt;
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::size_t n = v[i].size();
        std::vector<float> want(n);
        for (std::size_t c = 0; c < n; ++c) {
            double y = q[i][3 * n + c];
            for (int r = 0; r < 3; ++r) y += k[r] * q[i][r * n + c];
            want[c] = static_cast<float>(y);
        }
        if (!near(v[i], want, tol)) return std::nullopt;
    }
    f.k = 1.0f;
    return f;
}

// Whether the values (one per point) fit the row in the space, and with what constant.
std::optional<Fit> fitRow(const QuantityRow& row, bool view, bool perVertex,
                          const std::vector<ProbePoint>& points, const std::vector<int>& at,
                          const std::vector<std::vector<float>>& values, float tol,
                          bool specularDue) {
    std::vector<std::vector<float>> q;
    std::vector<std::vector<float>> v;
    for (std::size_t i = 0; i < at.size(); ++i) {
        q.push_back(quantityValue(row, points[static_cast<std::size_t>(at[i])], view, perVertex));
        v.push_back(values[i]);
        if (row.fit == QuantityFit::Terms) {
            if (q.back().size() != 4 * v.back().size()) return std::nullopt;
            continue;
        }
        if (v.back().size() == 4 && q.back().size() == 3 && row.form == QuantityForm::Point) {
            v.back() = asPoint(v.back());
        }
        if (v.back().size() != q.back().size()) return std::nullopt;
    }
    tol = std::max(tol, row.tolerance);
    Fit f{&row, view, 1.0f, perVertex};
    if (row.fit == QuantityFit::Terms) return fitTerms(f, q, v, tol, specularDue);
    switch (row.fit) {
        case QuantityFit::Terms:
            return std::nullopt;  // fitted above
        case QuantityFit::Exact: {
            // A quantity that is 0 at every point (the emission without its map) says nothing
            // of a value that is 0 too: the value is a constant.
            bool zero = true;
            for (std::size_t i = 0; i < v.size(); ++i) {
                if (!near(v[i], q[i], tol)) return std::nullopt;
                for (float x : q[i]) zero = zero && std::fabs(x) < 1e-6f;
            }
            if (zero) return std::nullopt;
            return f;
        }
        case QuantityFit::Scale: {
            double vq = 0, qq = 0;
            for (std::size_t i = 0; i < v.size(); ++i) {
                for (std::size_t c = 0; c < v[i].size(); ++c) {
                    vq += double(v[i][c]) * q[i][c];
                    qq += double(q[i][c]) * q[i][c];
                }
            }
            if (qq < 1e-10) return std::nullopt;
            f.k = static_cast<float>(vq / qq);
            if (f.k < 1e-3f) return std::nullopt;
            for (std::size_t i = 0; i < v.size(); ++i) {
                std::vector<float> kq = q[i];
                for (float& x : kq) x *= f.k;
                if (!near(v[i], kq, tol)) return std::nullopt;
            }
            return f;
        }
        case QuantityFit::Power: {
            if (perVertex) {
                // Each corner's own power, interpolated: at the exponent the images have.
                for (std::size_t i = 0; i < v.size(); ++i) {
                    const ProbePoint& p = points[static_cast<std::size_t>(at[i])];
                    if (!near(v[i], {perVertexPower(row, p, p.shininess)}, tol))
                        return std::nullopt;
                }
                f.k = points[static_cast<std::size_t>(at[0])].shininess;
                return f;
            }
            // The exponent as a multiple of each point's shininess (a Materials scene's is its
            // material's): the learner's is the same multiple everywhere.
            auto shininess = [&](std::size_t i) {
                return std::max(points[static_cast<std::size_t>(at[i])].shininess, 1e-3f);
            };
            std::vector<double> n;
            for (std::size_t i = 0; i < v.size(); ++i) {
                const double b = q[i][0], y = v[i][0];
                if (b > 0.05 && b < 0.995 && y > 1e-7 && y < 0.9999) {
                    n.push_back(std::log(y) / std::log(b) / shininess(i));
                }
            }
            if (n.empty()) return std::nullopt;
            std::sort(n.begin(), n.end());
            const float m = static_cast<float>(n[n.size() / 2]);
            f.k = m * shininess(0);
            if (!(f.k > 1e-3f && f.k < 4096.0f)) return std::nullopt;
            for (std::size_t i = 0; i < v.size(); ++i) {
                const float want = std::pow(std::max(q[i][0], 0.0f), m * shininess(i));
                if (!near(v[i], {want}, tol)) return std::nullopt;
            }
            return f;
        }
    }
    return std::nullopt;
}

bool rightFor(const QuantityRow& r, const ExerciseTraits& t) {
    const int blinn = t.specularModel == SpecularModel::Blinn ? 1 : 0;
    return r.right && (r.blinnOnly < 0 || r.blinnOnly == blinn);
}

// The right row that stands for a meant quantity in this exercise ("spec": Phong's or Blinn's).
const QuantityRow* rightRow(std::string_view meant, const ExerciseTraits& t) {
    for (const QuantityRow& r : quantityRows()) {
        if (r.meant == meant && rightFor(r, t)) return &r;
    }
    return nullptr;
}

std::string trimmed(const std::string& s) {
    const std::size_t a = s.find_first_not_of(" \t");
    if (a == std::string::npos) return {};
    const std::size_t b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}

// What the learner's value is, matched.
struct Match {
    VariableStatus status = VariableStatus::Unmatched;
    std::optional<Fit> fit;
    std::string meant;  // the quantity it stands for
    std::string relation;
    bool onlyView = false, onlyWorld = false;
    // Right, but another quantity than its name says (a `result` that is the ambient term
    // alone): it may carry a wrong value on to the output unseen.
    bool suspect = false;
};

Match matchValues(const glsl::Site& site, bool fromVertices, const std::vector<ProbePoint>& points,
                  const std::vector<int>& at, const std::vector<std::vector<float>>& values,
                  const ExerciseTraits& traits, float tol) {
    Match m;
    // A bool or an integer is the program's logic (a condition, a count, an index), not a
    // quantity of the chapter's: shown, never graded.
    const std::string& type = site.type;
    if (type == "bool" || type == "int" || type == "uint" || type.rfind("bvec", 0) == 0 ||
        type.rfind("ivec", 0) == 0 || type.rfind("uvec", 0) == 0) {
        m.status = VariableStatus::Logic;
        m.relation = type[0] == 'b' ? "a condition, not one of the chapter's quantities"
                                    : "an integer, not one of the chapter's quantities";
        return m;
    }
    std::string name = site.kind == glsl::Site::Kind::Return ? site.function : site.target;
    const std::string named(quantityNamed(name));
    std::vector<Fit> fits;
    std::map<std::string_view, std::pair<bool, bool>> spaces;  // key: fit in world, in view
    auto fitAll = [&](bool perVertex) {
        for (const QuantityRow& r : quantityRows()) {
            for (bool view : {false, true}) {
                if (view && r.form == QuantityForm::Value) continue;
                if (auto f = fitRow(r, view, perVertex, points, at, values, tol, traits.specular)) {
                    (view ? spaces[r.key].second : spaces[r.key].first) = true;
                    if (!view || !spaces[r.key].first) fits.push_back(*f);
                }
            }
        }
    };
    fitAll(false);
    // What the vertex stage computed (or the fragment received from it) may be a corner's
    // value interpolated: per-vertex lighting.
    const bool anyRight = std::any_of(fits.begin(), fits.end(), [&](const Fit& f) {
        return rightFor(*f.row, traits) && (named.empty() || f.row->meant == named);
    });
    if (fromVertices && !anyRight) {
        std::vector<Fit> perPixel = std::move(fits);
        fits.clear();
        fitAll(true);
        fits.insert(fits.end(), perPixel.begin(), perPixel.end());
    }
    // The same value at every pixel of every scene: a constant of the program's.
    bool constant = values.size() > 1;
    for (const auto& v : values) {
        for (std::size_t c = 0; c < v.size() && constant; ++c) {
            constant = std::fabs(v[c] - values[0][c]) <= 1e-6f * std::max(1.0f, std::fabs(v[c]));
        }
    }
    auto pick = [&](auto&& wanted) -> const Fit* {
        for (const Fit& f : fits) {
            if (wanted(f)) return &f;
        }
        return nullptr;
    };
    const Fit* chosen = nullptr;
    if (!named.empty()) {
        chosen =
            pick([&](const Fit& f) { return f.row->meant == named && rightFor(*f.row, traits); });
        if (chosen == nullptr) chosen = pick([&](const Fit& f) { return f.row->meant == named; });
    }
    // An attribute (aPos, aNormal, uv: the first rows) is what an input is; a value the program
    // computed that equals one where the model matrix is the identity is the quantity past it.
    // normalize()'s value is never the normal before it is normalized.
    const bool normalized =
        site.kind == glsl::Site::Kind::Part && site.target.rfind("normalize(", 0) == 0;
    if (chosen == nullptr && site.kind != glsl::Site::Kind::Input) {
        chosen = pick([&](const Fit& f) {
            return rightFor(*f.row, traits) && f.row->key != "aPos" && f.row->key != "aNormal" &&
                   f.row->key != "uv" && !(normalized && f.row->key == "Ni");
        });
    }
    if (chosen == nullptr) chosen = pick([&](const Fit& f) { return rightFor(*f.row, traits); });
    if (chosen == nullptr && !constant) chosen = pick([](const Fit&) { return true; });
    if (chosen == nullptr) {
        if (constant) {
            const QuantityRow* q = named.empty() ? nullptr : rightRow(named, traits);
            // A constant where a quantity that changes from pixel to pixel is due.
            bool varies = false;
            if (q != nullptr) {
                // A power's base raised to the point's exponent: a base that changes where its
                // power is 0 at every point (a light behind them all) is no change.
                auto valueAt = [&](int i) {
                    const ProbePoint& p = points[static_cast<std::size_t>(i)];
                    std::vector<float> v = quantityValue(*q, p, false);
                    if (q->fit == QuantityFit::Power && v.size() == 1) {
                        v[0] = std::pow(std::max(v[0], 0.0f), p.shininess);
                    }
                    return v;
                };
                const std::vector<float> first = valueAt(at[0]);
                for (int i : at) {
                    const std::vector<float> v = valueAt(i);
                    varies =
                        varies || (v.size() == first.size() && !v.empty() && !near(v, first, tol));
                }
            }
            if (varies) {
                m.status = VariableStatus::Wrong;
                m.meant = named;
                m.relation = "the same at every pixel of every scene, where " +
                             std::string(quantityText(*q, traits)) + " changes";
                return m;
            }
            m.status = VariableStatus::Constant;
            m.relation = "a constant: " + valueText(values[0]);
            return m;
        }
        m.status = VariableStatus::Unmatched;
        m.meant = named;
        return m;
    }
    m.fit = *chosen;
    m.meant = std::string(chosen->row->meant);
    const auto sp = spaces[chosen->row->key];
    m.onlyView = sp.second && !sp.first;
    m.onlyWorld = sp.first && !sp.second && chosen->row->form != QuantityForm::Value;
    const bool gouraud = traits.evaluate == Evaluate::Vertex;
    if (rightFor(*chosen->row, traits) && chosen->perVertex && !gouraud) {
        m.status = VariableStatus::Wrong;
        m.relation = std::string(quantityText(*chosen->row, traits)) +
                     " computed per vertex and interpolated (Gouraud's), where the exercise "
                     "lights each fragment";
    } else if (rightFor(*chosen->row, traits)) {
        m.status = VariableStatus::Right;
        m.suspect = !named.empty() && named != m.meant && rightRow(named, traits) != nullptr;
        m.relation = std::string(quantityText(*chosen->row, traits));
        if (chosen->perVertex) m.relation += ", per vertex";
        if (chosen->row->fit == QuantityFit::Power) {
            // k: the exponent at the first point; the shininess due there.
            const float due = points[static_cast<std::size_t>(at[0])].shininess;
            const bool asSet = !traits.setsUniforms() || std::fabs(chosen->k - due) <= 1e-2f * due;
            // The learner's own shininess (the Basic Lighting exercises) is whatever was found,
            // but an exponent below 1 is no shininess; where phonglab sets it, its reciprocal.
            const bool reciprocal = traits.setsUniforms()
                                        ? std::fabs(chosen->k * due - 1.0f) < 0.05f
                                        : chosen->k < 1.0f;
            if (reciprocal) {
                m.status = VariableStatus::Wrong;
                m.relation = "the specular base to the power " + numberText(chosen->k) + " (1/" +
                             numberText(1.0f / chosen->k) +
                             "): pow() takes the shininess itself, not its reciprocal";
            } else if (chosen->k < 1.0f || !asSet) {
                m.status = VariableStatus::Wrong;
                m.relation = "the specular base to the power " + numberText(chosen->k) +
                             ", where the shininess is " + numberText(due);
            } else {
                m.relation += ", shininess " + numberText(chosen->k);
            }
        } else if (chosen->row->fit == QuantityFit::Scale && std::fabs(chosen->k - 1.0f) > 1e-3f) {
            m.relation += ", times " + numberText(chosen->k);
        }
    } else if (chosen->row->right) {
        // A right form of the other specular model.
        m.status = VariableStatus::Wrong;
        m.relation = std::string(quantityText(*chosen->row, traits)) +
                     (traits.specularModel == SpecularModel::Blinn
                          ? ": Phong's, where the exercise is Blinn-Phong's N.H"
                          : ": Blinn-Phong's, where the exercise is Phong's R.V");
    } else {
        m.status = VariableStatus::Wrong;
        m.relation = std::string(quantityText(*chosen->row, traits));
    }
    if (m.onlyView) m.relation += " (view space)";
    return m;
}

// Pixels of a scene to probe: where the reference sees the object, the brightest highlight, a
// lit point, and one turned from the light when there is one (unclamped dot products show).
std::vector<std::pair<int, int>> probePixels(const Scene& expected, std::size_t most) {
    struct Candidate {
        int x, y;
        float nDotL, rDotV;
    };
    std::vector<Candidate> found;
    const int step = std::max(4, std::min(expected.width, expected.height) / 24);
    for (int y = step / 2; y < expected.height; y += step) {
        for (int x = step / 2; x < expected.width; x += step) {
            // The ledger alone: a probe point's light quantities are not needed to choose.
            const PixelLedger l = referenceLedger(expected, x, y);
            if (l.hit != SurfaceKind::Object || l.lights.empty()) continue;
            found.push_back({x, y, l.lights[0].nDotL, l.lights[0].rDotV});
        }
    }
    std::vector<std::pair<int, int>> out;
    if (found.empty()) return out;
    auto take = [&](auto better) {
        const auto it = std::max_element(found.begin(), found.end(), better);
        const std::pair<int, int> xy{it->x, it->y};
        if (std::find(out.begin(), out.end(), xy) == out.end()) out.push_back(xy);
    };
    take([](const Candidate& a, const Candidate& b) { return a.rDotV < b.rDotV; });
    std::sort(found.begin(), found.end(),
              [](const Candidate& a, const Candidate& b) { return a.nDotL < b.nDotL; });
    auto add = [&](const Candidate& c) {
        const std::pair<int, int> xy{c.x, c.y};
        if (std::find(out.begin(), out.end(), xy) == out.end()) out.push_back(xy);
    };
    add(found[found.size() * 2 / 3]);
    if (found.front().nDotL < -0.05f) add(found.front());
    // More, spread over the lit ones, where more are asked for.
    for (std::size_t k = 1; out.size() < most && k < 8; ++k) add(found[found.size() * k / 8]);
    if (out.size() > most) out.resize(most);
    return out;
}

// Whether a function of the fragment stage takes one of the light structs (its value is then
// one light's).
bool takesLight(const std::string& function, const glsl::PrintedStage& printed) {
    const auto params = printed.parameterTypes.find(function);
    if (params == printed.parameterTypes.end()) return false;
    for (const std::string& type : params->second) {
        for (const auto& [name, globalType] : printed.globalTypes) {
            if (globalType == type && learnerLightStruct(name) != nullptr) return true;
        }
    }
    return false;
}

// Which of the scene's lights a traced value of the fragment stage is of: in a helper that takes
// a light struct (CalcPointLight(PointLight light, ...)) the light of the uniform of that type,
// the helper's how-manieth call the how-manieth of an array's (the chapter's loop over
// pointLights, in order); light 0 elsewhere.
std::size_t lightOfValue(const glsl::Site& site, int occurrence, const glsl::PrintedStage& printed,
                         const Scene& scene) {
    if (site.function.empty() || site.function == "main") return 0;
    const auto params = printed.parameterTypes.find(site.function);
    if (params == printed.parameterTypes.end()) return 0;
    const std::vector<LightKind> kinds = lightKinds(scene);
    for (const std::string& type : params->second) {
        for (const auto& [name, globalType] : printed.globalTypes) {
            if (globalType != type) continue;
            const LearnerLightStruct* light = learnerLightStruct(name);
            if (light == nullptr) continue;
            const int element = light->count == 1 ? 0 : occurrence;
            if (const auto at = learnerLightIndex(*light, element, kinds)) return *at;
        }
    }
    return 0;
}

}  // namespace

LineAnalysis analyzeLines(SceneRenderer& renderer, const LearnerTrace& trace,
                          const LineAnalysisRequest& request) {
    LineAnalysis out;
    out.imagesPass = request.imagesPass;
    if (!trace.ok()) {
        out.unavailable = trace.error();
        return out;
    }
    if (request.scenes.empty()) {
        out.unavailable = "no scene to probe";
        return out;
    }
    // The points: the pixel shown first, then each scene's probes.
    std::vector<ProbePoint> points;
    std::vector<PixelTrace> traces;
    std::vector<std::size_t> sceneOf;
    auto probe = [&](std::size_t s, int x, int y) {
        const ProbeScene& ps = request.scenes[s];
        ProbePoint p = probePoint(ps.expected, ps.name, request.traits, x, y);
        if (!p.onObject) return false;
        // The shown pixel's triangle: each corner's vertex stage too (aPos, model space).
        std::vector<glm::vec3> corners;
        if (points.empty() && p.hasCorners) {
            const glm::mat4 toModel = glm::inverse(p.model);
            for (const glm::vec3& c : p.corners)
                corners.push_back(glm::vec3(toModel * glm::vec4(c, 1.0f)));
        }
        PixelTrace t = trace.at(renderer, ps.drawn, x, y, corners);
        if (!t.drawn) return false;
        points.push_back(std::move(p));
        traces.push_back(std::move(t));
        sceneOf.push_back(s);
        return true;
    };
    bool shown = request.x >= 0 && probe(0, request.x, request.y);
    for (std::size_t s = 0; s < request.scenes.size(); ++s) {
        for (const auto& [x, y] : probePixels(request.scenes[s].expected,
                                              static_cast<std::size_t>(request.pointsPerScene))) {
            if (shown && s == 0 && x == request.x && y == request.y) continue;
            probe(s, x, y);
        }
    }
    if (points.empty()) {
        out.unavailable =
            "your program draws none of the pixels where the reference sees the object";
        return out;
    }
    // Where the learner's program draws another point of the surface than the reference (its
    // gl_Position is not the chapter's), the quantities are the ones at its point.
    for (std::size_t i = 0; i < points.size(); ++i) {
        const std::vector<float>* aPos = nullptr;
        const std::vector<float>* aNormal = nullptr;
        for (const TraceValue& v : traces[i].vertex.values) {
            const glsl::Site& site = trace.vertexSites()[static_cast<std::size_t>(v.site)];
            if (site.kind != glsl::Site::Kind::Input || v.values.size() != 3) continue;
            if (site.root == "aPos") aPos = &v.values;
            if (site.root == "aNormal") aNormal = &v.values;
        }
        if (aPos == nullptr ||
            near(*aPos, quantityValue(*quantityRow("aPos"), points[i], false), request.tolerance))
            continue;
        const glm::vec3 at((*aPos)[0], (*aPos)[1], (*aPos)[2]);
        glm::vec3 n(0.0f);
        if (aNormal != nullptr) n = glm::vec3((*aNormal)[0], (*aNormal)[1], (*aNormal)[2]);
        points[i] = movedTo(points[i], at, aNormal != nullptr ? &n : nullptr);
    }
    out.scene = points[0].scene;
    out.x = points[0].x;
    out.y = points[0].y;
    out.points = static_cast<int>(points.size());

    // Each traced value over the points.
    const std::vector<glsl::Site>* sites[2] = {&trace.vertexSites(), &trace.fragmentSites()};
    std::map<Key, std::pair<std::vector<int>, std::vector<std::vector<float>>>> over;
    for (std::size_t i = 0; i < traces.size(); ++i) {
        const StageTrace* stages[2] = {&traces[i].vertex, &traces[i].fragment};
        for (int s = 0; s < 2; ++s) {
            for (const TraceValue& v : stages[s]->values) {
                auto& [at, values] = over[Key{s, v.site, v.occurrence}];
                at.push_back(static_cast<int>(i));
                values.push_back(v.values);
            }
        }
    }

    // The rows in the order the shown pixel ran them, each matched.
    // The points' quantities of each light a value is of (light 0's are `points`), and of the
    // sum of some lights (a mask of them; 0: all).
    std::map<std::pair<std::size_t, std::uint32_t>, std::vector<ProbePoint>> lightPoints;
    auto pointsOf = [&](std::size_t light,
                        std::uint32_t summed = 0) -> const std::vector<ProbePoint>& {
        if (light == 0 && summed == 0) return points;
        auto [it, added] = lightPoints.try_emplace(std::pair{light, summed});
        if (added) {
            for (std::size_t i = 0; i < points.size(); ++i) {
                const Scene& expected = request.scenes[sceneOf[i]].expected;
                ProbePoint p = light != 0 && light < expected.lights.size()
                                   ? forLight(points[i], expected, light)
                                   : points[i];
                if (summed != 0) p.summedLights = summed;
                it->second.push_back(std::move(p));
            }
        }
        return it->second;
    };
    struct Entry {
        Key key;
        const glsl::Site* site;
        std::size_t light = 0;     // which light its quantities are of
        std::uint32_t summed = 0;  // main's sum of the lights' colours: those it has (0: all)
        ExerciseTraits traits;     // the request's, of that light's kind
        Match match;
        std::vector<float> yours;
        std::vector<int> deps;
        bool bad = false, culpable = false;
    };
    std::vector<Entry> entries;
    const StageTrace* shownStages[2] = {&traces[0].vertex, &traces[0].fragment};
    for (int s = 0; s < 2; ++s) {
        for (const TraceValue& v : shownStages[s]->values) {
            const Key key{s, v.site, v.occurrence};
            const auto& [at, values] = over[key];
            Entry e{key,
                    &(*sites[s])[static_cast<std::size_t>(v.site)],
                    0,
                    0,
                    request.traits,
                    {},
                    v.values,
                    {},
                    false,
                    false};
            if (s == 1) {
                e.light = lightOfValue(*e.site, v.occurrence, trace.fragmentPrinted(),
                                       request.scenes[0].expected);
                // A value made of a light's helper (result += CalcPointLight(...)): the sum
                // so far, the lights of the value it adds to and the latest call's, in whatever
                // order the program adds them.
                for (const std::string& r : e.site->reads) {
                    const bool helper = !r.empty() && r.back() == ')';
                    if (helper && !takesLight(r.substr(0, r.size() - 2), trace.fragmentPrinted()))
                        continue;
                    for (std::size_t j = entries.size(); j-- > 0;) {
                        const Entry& w = entries[j];
                        if (w.key.stage != 1 || w.site->root != r) continue;
                        if (helper) {
                            e.summed |= 1u << w.light;
                        } else {
                            e.summed |= w.summed;
                        }
                        break;
                    }
                }
            }
            const std::vector<ProbePoint>& lit = pointsOf(e.light, e.summed);
            if (e.light != 0) e.traits.light = request.scenes[0].expected.lights[e.light].kind;
            const bool fromVertices = s == 0 || e.site->kind == glsl::Site::Kind::Input;
            e.match =
                matchValues(*e.site, fromVertices, lit, at, values, e.traits, request.tolerance);
            entries.push_back(std::move(e));
        }
    }

    // The program's space: where most vectors that fit one space only are. A vector in the
    // other is wrong there (lightPos in world space less a view-space FragPos matches nothing,
    // but a view-space normal beside world-space vectors matches a right quantity).
    int view = 0, world = 0;
    for (const Entry& e : entries) {
        if (e.match.status != VariableStatus::Right) continue;
        view += e.match.onlyView;
        world += e.match.onlyWorld;
    }
    const bool viewSpace =
        view > world || (view == world && request.traits.space == LightingSpace::View);
    for (Entry& e : entries) {
        if (e.match.status != VariableStatus::Right) continue;
        if ((viewSpace && e.match.onlyWorld) || (!viewSpace && e.match.onlyView)) {
            e.match.status = VariableStatus::Wrong;
            e.match.relation += viewSpace
                                    ? ": in world space, where your program works in view space"
                                    : ": in view space, where your program works in world space";
        }
    }

    // The data flow: what each value was made of, the latest value of each variable it reads.
    for (std::size_t i = 0; i < entries.size(); ++i) {
        Entry& e = entries[i];
        // The latest value of each part of `root` before entry `before`: a struct's members and
        // an array's elements (`dirs[0]`, `dirs[1]`) each its own, back to the last assignment
        // of the whole.
        auto latest = [&](int stage, const std::string& root, std::size_t before) {
            std::vector<int> found;
            std::vector<std::string> parts;
            for (std::size_t j = before; j-- > 0;) {
                const Entry& w = entries[j];
                if (w.key.stage != stage || w.site->root != root) continue;
                if (std::find(parts.begin(), parts.end(), w.site->target) != parts.end()) continue;
                parts.push_back(w.site->target);
                found.push_back(static_cast<int>(j));
                if (w.site->target == root) break;
            }
            return found;
        };
        std::vector<std::string> reads = e.site->reads;
        if (e.site->kind == glsl::Site::Kind::Input) reads = {e.site->root};
        for (const std::string& r : reads) {
            std::vector<int> from;
            if (e.site->kind != glsl::Site::Kind::Input) from = latest(e.key.stage, r, i);
            // A fragment input is the vertex stage's output of its name.
            if (from.empty() && e.key.stage == 1) from = latest(0, r, entries.size());
            for (int j : from) {
                if (j != static_cast<int>(i)) e.deps.push_back(j);
            }
        }
        e.bad =
            e.match.status == VariableStatus::Wrong || e.match.status == VariableStatus::Unmatched;
    }
    // A wrong value is to blame where it reaches the output wrong: it is an output, or a value
    // made of it is wrong too (a reversed viewDir with a reversed reflect is right again).
    // A right value that is another quantity than its name says passes the blame on too (the
    // cone's intensity 0 making a `result` that is the ambient term alone).
    for (std::size_t i = entries.size(); i-- > 0;) {
        Entry& e = entries[i];
        if (!e.bad && !e.match.suspect) continue;
        bool readerBad = false, read = false;
        for (std::size_t j = i + 1; j < entries.size(); ++j) {
            if (std::find(entries[j].deps.begin(), entries[j].deps.end(), static_cast<int>(i)) ==
                entries[j].deps.end()) {
                continue;
            }
            read = true;
            readerBad = readerBad || entries[j].culpable;
        }
        e.culpable = readerBad ||
                     (e.bad && ((e.site->output && e.key.stage == 1) ||
                                (!read && e.site->output && e.site->root.rfind("gl_", 0) == 0)));
    }
    int firstIndex = -1;
    // A light the sum leaves out (Multiple lights' loop stopping short, the flashlight never
    // added): its helper ran fewer times than the scene has lights of its kind. Named at the
    // last line that adds the helper's colour, or at the output where none does.
    std::string missingLight;
    std::uint32_t missingLights = 0;                // the lights of the kind left out
    const bool cut = traces[0].fragment.truncated;  // the later calls may be past the cut
    if (!request.imagesPass && !cut) {
        const glsl::PrintedStage& printed = trace.fragmentPrinted();
        const Scene& scene0 = request.scenes[0].expected;
        for (const LearnerLightStruct& ls : kLearnerLightStructs) {
            if (ls.anyKind || !missingLight.empty()) continue;
            const auto declared = printed.globalTypes.find(ls.name);
            if (declared == printed.globalTypes.end()) continue;
            // The lights of its kind the struct holds: the scene's, up to its array's size.
            int inScene = 0;
            for (const Light& l : scene0.lights) inScene += l.kind == ls.kind ? 1 : 0;
            const auto size = printed.globalArraySizes.find(ls.name);
            inScene = std::min(inScene, size != printed.globalArraySizes.end() ? size->second : 1);
            for (const auto& [function, types] : printed.parameterTypes) {
                if (std::find(types.begin(), types.end(), declared->second) == types.end()) {
                    continue;
                }
                const std::string returned = function + "()";
                int calls = 0, adds = -1, output = -1;
                for (std::size_t i = 0; i < entries.size(); ++i) {
                    const Entry& e = entries[i];
                    if (e.key.stage != 1) continue;
                    if (e.site->root == returned) calls = std::max(calls, e.key.occurrence + 1);
                    const auto& r = e.site->reads;
                    if (e.site->function == "main" &&
                        std::find(r.begin(), r.end(), returned) != r.end()) {
                        adds = static_cast<int>(i);
                    }
                    if (e.site->output) output = static_cast<int>(i);
                }
                if (calls >= inScene) continue;
                const std::string name = std::string(ls.name);
                const int n = inScene;
                if (ls.count == 1) {
                    missingLight = "the colour without " + name + ": " + function +
                                   " never runs at this pixel (add " + function + "(" + name +
                                   ", ...) to the result)";
                } else {
                    missingLight = "the sum without " + name + "[" + std::to_string(calls) + "]" +
                                   (n - calls > 1 ? " to [" + std::to_string(n - 1) + "]" : "") +
                                   ": " + function + " ran " + std::to_string(calls) + " time" +
                                   (calls == 1 ? "" : "s") + " at this pixel, the scene has " +
                                   std::to_string(n) + " (" + name + "[0] to [" +
                                   std::to_string(n - 1) +
                                   "]): the loop is to run while i < NR_POINT_LIGHTS";
                }
                firstIndex = calls > 0 && adds >= 0 ? adds : output;
                for (std::size_t k = 0; k < scene0.lights.size(); ++k) {
                    if (scene0.lights[k].kind == ls.kind) missingLights |= 1u << k;
                }
                break;
            }
        }
    }
    if (!request.imagesPass && firstIndex < 0) {
        for (std::size_t i = 0; i < entries.size(); ++i) {
            if (entries[i].culpable && entries[i].bad) {
                firstIndex = static_cast<int>(i);
                break;
            }
        }
    }
    // What follows from it: wrong values made of it, directly or not.
    std::vector<bool> follows(entries.size(), false);
    if (firstIndex >= 0) {
        follows[static_cast<std::size_t>(firstIndex)] = true;
        for (std::size_t i = static_cast<std::size_t>(firstIndex) + 1; i < entries.size(); ++i) {
            for (int d : entries[i].deps)
                follows[i] = follows[i] || follows[static_cast<std::size_t>(d)];
        }
    }

    for (const auto& [stage, name] :
         {std::pair{&traces[0].vertex, "vertex"}, std::pair{&traces[0].fragment, "fragment"}}) {
        if (!stage->truncated) continue;
        out.truncated = std::string("the ") + name + " stage's values stop after " +
                        std::to_string(glsl::kTraceLimit) +
                        " floats (a loop that runs on): what it ran after them is not shown";
    }
    // The shown pixel's corners, where all three were read.
    std::vector<const StageTrace*> cornerTraces;
    for (const StageTrace& c : traces[0].corners) {
        if (!c.problem.empty()) {
            out.cornersMissing =
                "the corners of the triangle at the pixel are not shown: " + c.problem +
                " (your gl_Position is not the chapter's there)";
            cornerTraces.clear();
            break;
        }
        cornerTraces.push_back(&c);
    }
    if (traces[0].corners.empty())
        out.cornersMissing = "the reference has no triangle at the pixel";
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const Entry& e = entries[i];
        const ProbePoint& p0 = pointsOf(e.light, e.summed)[0];
        const glsl::StageTree& tree = e.key.stage == 0 ? trace.vertexTree() : trace.fragmentTree();
        VariableRow row;
        row.stage = e.key.stage == 0 ? "vertex" : "fragment";
        row.file = e.key.stage == 0 ? request.files.vertex : request.files.fragment;
        row.line = e.site->line;
        row.code = trimmed(tree.lineText(e.site->line));
        row.variable = e.site->target;
        row.type = e.site->type;
        row.function = e.site->function;
        row.occurrence = e.key.occurrence;
        row.yours = e.yours;
        row.status = e.match.status;
        row.relation = e.match.relation;
        row.quantity = e.match.meant;
        const QuantityRow* q = row.quantity.empty() ? nullptr : rightRow(row.quantity, e.traits);
        // What the quantity is at a point (the pixel, or a corner, where no interpolation is).
        auto expectedAt = [&](const ProbePoint& at, bool perVertex) {
            std::vector<float> expected = quantityValue(*q, at, viewSpace, perVertex);
            if (q->fit == QuantityFit::Terms || expected.empty()) return std::vector<float>{};
            if (q->fit == QuantityFit::Power) {
                expected = {perVertex ? perVertexPower(*q, at, at.shininess)
                                      : std::pow(std::max(expected[0], 0.0f), at.shininess)};
            }
            if (e.yours.size() == 4 && expected.size() == 3) expected.push_back(1.0f);
            return expected;
        };
        if (e.key.stage == 0 && !cornerTraces.empty()) {
            for (std::size_t k = 0; k < cornerTraces.size(); ++k) {
                std::vector<float> yours;
                for (const TraceValue& v : cornerTraces[k]->values) {
                    if (v.site == e.key.site && v.occurrence == e.key.occurrence) yours = v.values;
                }
                row.cornersYours.push_back(yours);
                row.cornersExpected.push_back(
                    q != nullptr && !yours.empty()
                        ? expectedAt(cornerPoint(p0, static_cast<int>(k)), false)
                        : std::vector<float>{});
            }
        }
        if (q != nullptr) {
            const bool perVertex =
                e.match.fit && e.match.fit->perVertex && e.traits.evaluate == Evaluate::Vertex;
            row.expected = expectedAt(p0, perVertex);
            if (row.status == VariableStatus::Unmatched) {
                row.relation = "none of the forms of " + std::string(quantityText(*q, e.traits)) +
                               " that phonglab knows";
            }
        } else if (row.status == VariableStatus::Unmatched) {
            row.relation = "none of the chapter's quantities";
        }
        row.part = e.site->kind == glsl::Site::Kind::Part;
        row.first = static_cast<int>(i) == firstIndex;
        if (row.first && !missingLight.empty()) {
            row.status = VariableStatus::Wrong;
            row.relation = missingLight;
            // What the sum is with them (all of the lights at the output).
            const QuantityRow* result = quantityRow("result");
            const bool atOutput = e.site->output;
            std::vector<float> with = quantityValue(
                *result, pointsOf(0, atOutput ? 0 : e.summed | missingLights)[0], viewSpace);
            if (e.yours.size() == 4 && with.size() == 3) with.push_back(1.0f);
            if (with.size() == e.yours.size()) row.expected = with;
        }
        if (!row.first && follows[i] && entries[i].bad)
            row.followsFrom = entries[static_cast<std::size_t>(firstIndex)].site->line;
        out.variables.push_back(std::move(row));
    }
    if (firstIndex >= 0) {
        const VariableRow& r = out.variables[static_cast<std::size_t>(firstIndex)];
        LineFinding f;
        f.file = r.file;
        f.line = r.line;
        f.code = r.code;
        f.variable = r.variable;
        f.yours = r.yours;
        f.expected = r.expected;
        f.relation = r.relation;
        if (const QuantityRow* q =
                r.quantity.empty()
                    ? nullptr
                    : rightRow(r.quantity, entries[static_cast<std::size_t>(firstIndex)].traits)) {
            f.quantity =
                std::string(quantityText(*q, entries[static_cast<std::size_t>(firstIndex)].traits));
        }
        // Its own parts: those that ran just before it (a statement over several lines has
        // parts on each).
        for (std::size_t i = static_cast<std::size_t>(firstIndex); i-- > 0;) {
            const VariableRow& p = out.variables[i];
            if (!p.part || p.stage != r.stage) break;
            f.parts.insert(f.parts.begin(), p);
        }
        // What matches nothing whole may have a part that is a known wrong form.
        if (r.status == VariableStatus::Unmatched) {
            for (const VariableRow& p : f.parts) {
                if (p.status != VariableStatus::Wrong) continue;
                f.relation =
                    "of its parts, " + p.variable + " is " + valueText(p.yours) + ": " + p.relation;
                break;
            }
        }
        out.first = f;
    }
    return out;
}

LineAnalysisRequest sceneRequest(const Scene& scene, const LearnerProgram& program, int x, int y,
                                 bool imagesPass) {
    LineAnalysisRequest q;
    q.traits.specularModel = scene.shading.specular;
    q.traits.space = scene.shading.space;
    q.traits.evaluate = scene.shading.evaluate;
    // A directional light's vectors in its own words (from light.direction).
    if (!scene.lights.empty()) q.traits.light = scene.lights.front().kind;
    if (program.samplers() != 0) {
        q.traits.uniforms = ExerciseUniforms::Maps;
    } else if (program.fragmentText().find("material.") != std::string::npos) {
        q.traits.uniforms = ExerciseUniforms::Materials;
    }
    Scene expected = scene;
    expected.program.reset();
    q.scenes = {{"this scene", scene, expected}};
    q.x = x;
    q.y = y;
    if (scene.program) q.files = *scene.program;
    q.pointsPerScene = 8;
    q.imagesPass = imagesPass;
    if (q.traits.usesMaps()) q.tolerance = kTexelTolerance;
    return q;
}

LineAnalysis sceneLineAnalysis(SceneRenderer& renderer, const LearnerProgram& program,
                               const LearnerTrace& trace, const Scene& scene, int x, int y,
                               float tolerance, const MeshSource& meshes) {
    Scene expected = scene;
    expected.program.reset();
    const bool pass = withinSpine(
        compareWithReference(renderImage(renderer, scene, DrawDescription{}.withProgram(program)),
                             renderReference(expected, meshes)));
    LineAnalysisRequest q = sceneRequest(scene, program, x, y, pass);
    q.tolerance = std::max(q.tolerance, tolerance);
    return analyzeLines(renderer, trace, q);
}

LineAnalysisRequest checkRequest(const CheckReport& r, const std::vector<BatteryScene>& battery,
                                 const LearnerShaderFiles& files) {
    constexpr std::size_t kMostScenes = 6;
    LineAnalysisRequest q;
    q.traits = r.exercise->traits;
    q.imagesPass = r.passed;
    q.files = files;
    std::vector<std::size_t> order;
    auto add = [&](std::size_t i) {
        if (order.size() < kMostScenes && std::find(order.begin(), order.end(), i) == order.end()) {
            order.push_back(i);
        }
    };
    for (std::size_t i = 0; i < battery.size(); ++i) {
        if (r.diagnosis && battery[i].name == r.diagnosis->pixelScene) add(i);
    }
    for (std::size_t i = 0; i < battery.size() && i < r.scenes.size(); ++i) {
        if (!r.scenes[i].passed) add(i);
    }
    for (std::size_t i = 0; i < battery.size(); ++i) add(i);
    // Where phonglab sets the uniforms, the images must be the chapter's at them: what was
    // found of them (a shininess not times 128) is the learner's, not what is due.
    const LearnerConstants due = r.exercise->traits.setsUniforms() ? kConstantsAsSet : r.found;
    if (q.traits.usesMaps()) q.tolerance = std::max(q.tolerance, kTexelTolerance);
    for (std::size_t i : order) {
        q.scenes.push_back(
            {battery[i].name, battery[i].scene, expectedScene(r.exercise, battery[i], due)});
    }
    if (r.diagnosis && !order.empty() && battery[order[0]].name == r.diagnosis->pixelScene) {
        q.x = r.diagnosis->x;
        q.y = r.diagnosis->y;
    }
    return q;
}

void addLineFinding(CheckReport& r, const LineAnalysis& a) {
    if (!r.diagnosis || !a.first) return;
    Diagnosis& d = *r.diagnosis;
    d.line = a.first;
    // The terms' verdicts can say what is not so (a highlight that is not there, a term
    // missing that the images have): the line says what is.
    if (d.termsMessage) d.message = lineFindingText(*a.first);
    // A wrong vector upstream of the terms leaves the constants' fit a term at strength 0
    // that the images have (in the wrong place): a missing term is not said then.
    for (const VariableRow& v : a.variables) {
        if (!v.first) continue;
        static const std::string_view kUpstream[] = {"P", "clip", "Ni", "N", "L",           "Lu",
                                                     "V", "Vu",   "R",  "H", "lightPosView"};
        bool upstream = v.stage == "vertex";
        for (std::string_view k : kUpstream) upstream = upstream || v.quantity == k;
        if (upstream) r.missingTerms.clear();
    }
}

}  // namespace phonglab
