// Printing glslang's tree back as GLSL: declarations, functions and statements each on lines
// of their own that keep the learner's line; expressions fully parenthesised; the probes.
#include "glsl/glsl_printer.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

#include "glsl/stage_tree.h"

namespace phonglab::glsl {

namespace {

using glslang::TIntermAggregate;
using glslang::TIntermBinary;
using glslang::TIntermBranch;
using glslang::TIntermConstantUnion;
using glslang::TIntermLoop;
using glslang::TIntermSelection;
using glslang::TIntermSymbol;
using glslang::TIntermTyped;
using glslang::TIntermUnary;
using glslang::TOperator;
using glslang::TType;

// What the printer does not print: the stage is printed whole or not at all.
struct Unsupported : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// The built-in functions glslang turns into operators, by their GLSL names.
const char* builtinName(TOperator op) {
    switch (op) {
        // clang-format off
        case glslang::EOpRadians: return "radians";
        case glslang::EOpDegrees: return "degrees";
        case glslang::EOpSin: return "sin";
        case glslang::EOpCos: return "cos";
        case glslang::EOpTan: return "tan";
        case glslang::EOpAsin: return "asin";
        case glslang::EOpAcos: return "acos";
        case glslang::EOpAtan: return "atan";
        case glslang::EOpSinh: return "sinh";
        case glslang::EOpCosh: return "cosh";
        case glslang::EOpTanh: return "tanh";
        case glslang::EOpPow: return "pow";
        case glslang::EOpExp: return "exp";
        case glslang::EOpLog: return "log";
        case glslang::EOpExp2: return "exp2";
        case glslang::EOpLog2: return "log2";
        case glslang::EOpSqrt: return "sqrt";
        case glslang::EOpInverseSqrt: return "inversesqrt";
        case glslang::EOpAbs: return "abs";
        case glslang::EOpSign: return "sign";
        case glslang::EOpFloor: return "floor";
        case glslang::EOpTrunc: return "trunc";
        case glslang::EOpRound: return "round";
        case glslang::EOpRoundEven: return "roundEven";
        case glslang::EOpCeil: return "ceil";
        case glslang::EOpFract: return "fract";
        case glslang::EOpMin: return "min";
        case glslang::EOpMax: return "max";
        case glslang::EOpClamp: return "clamp";
        case glslang::EOpMix: return "mix";
        case glslang::EOpStep: return "step";
        case glslang::EOpSmoothStep: return "smoothstep";
        case glslang::EOpIsNan: return "isnan";
        case glslang::EOpIsInf: return "isinf";
        case glslang::EOpLength: return "length";
        case glslang::EOpDistance: return "distance";
        case glslang::EOpDot: return "dot";
        case glslang::EOpCross: return "cross";
        case glslang::EOpNormalize: return "normalize";
        case glslang::EOpFaceForward: return "faceforward";
        case glslang::EOpReflect: return "reflect";
        case glslang::EOpRefract: return "refract";
        case glslang::EOpDPdx: return "dFdx";
        case glslang::EOpDPdy: return "dFdy";
        case glslang::EOpFwidth: return "fwidth";
        case glslang::EOpOuterProduct: return "outerProduct";
        case glslang::EOpDeterminant: return "determinant";
        case glslang::EOpMatrixInverse: return "inverse";
        case glslang::EOpTranspose: return "transpose";
        case glslang::EOpAny: return "any";
        case glslang::EOpAll: return "all";
        case glslang::EOpVectorLogicalNot: return "not";
        case glslang::EOpVectorEqual: return "equal";
        case glslang::EOpVectorNotEqual: return "notEqual";
        case glslang::EOpTextureQuerySize: return "textureSize";
        case glslang::EOpTexture: return "texture";
        case glslang::EOpTextureProj: return "textureProj";
        case glslang::EOpTextureLod: return "textureLod";
        case glslang::EOpTextureOffset: return "textureOffset";
        case glslang::EOpTextureFetch: return "texelFetch";
        case glslang::EOpTextureGrad: return "textureGrad";
        // clang-format on
        default:
            return nullptr;
    }
}

// The infix operators; the relational ones on vectors are functions (lessThan).
const char* infix(TOperator op) {
    switch (op) {
        // clang-format off
        case glslang::EOpAdd: return "+";
        case glslang::EOpSub: return "-";
        case glslang::EOpMul:
        case glslang::EOpVectorTimesScalar:
        case glslang::EOpVectorTimesMatrix:
        case glslang::EOpMatrixTimesVector:
        case glslang::EOpMatrixTimesScalar:
        case glslang::EOpMatrixTimesMatrix: return "*";
        case glslang::EOpDiv: return "/";
        case glslang::EOpRightShift: return ">>";
        case glslang::EOpLeftShift: return "<<";
        case glslang::EOpAnd: return "&";
        case glslang::EOpInclusiveOr: return "|";
        case glslang::EOpExclusiveOr: return "^";
        case glslang::EOpEqual: return "==";
        case glslang::EOpNotEqual: return "!=";
        case glslang::EOpLessThan: return "<";
        case glslang::EOpGreaterThan: return ">";
        case glslang::EOpLessThanEqual: return "<=";
        case glslang::EOpGreaterThanEqual: return ">=";
        case glslang::EOpLogicalOr: return "||";
        case glslang::EOpLogicalXor: return "^^";
        case glslang::EOpLogicalAnd: return "&&";
        case glslang::EOpAssign: return "=";
        case glslang::EOpAddAssign: return "+=";
        case glslang::EOpSubAssign: return "-=";
        case glslang::EOpMulAssign:
        case glslang::EOpVectorTimesMatrixAssign:
        case glslang::EOpVectorTimesScalarAssign:
        case glslang::EOpMatrixTimesScalarAssign:
        case glslang::EOpMatrixTimesMatrixAssign: return "*=";
        case glslang::EOpDivAssign: return "/=";
        case glslang::EOpModAssign: return "%=";
        case glslang::EOpAndAssign: return "&=";
        case glslang::EOpInclusiveOrAssign: return "|=";
        case glslang::EOpExclusiveOrAssign: return "^=";
        case glslang::EOpLeftShiftAssign: return "<<=";
        case glslang::EOpRightShiftAssign: return ">>=";
        // clang-format on
        default:
            return nullptr;
    }
}

bool isAssignment(TOperator op) {
    switch (op) {
        case glslang::EOpAssign:
        case glslang::EOpAddAssign:
        case glslang::EOpSubAssign:
        case glslang::EOpMulAssign:
        case glslang::EOpVectorTimesMatrixAssign:
        case glslang::EOpVectorTimesScalarAssign:
        case glslang::EOpMatrixTimesScalarAssign:
        case glslang::EOpMatrixTimesMatrixAssign:
        case glslang::EOpDivAssign:
        case glslang::EOpModAssign:
        case glslang::EOpAndAssign:
        case glslang::EOpInclusiveOrAssign:
        case glslang::EOpExclusiveOrAssign:
        case glslang::EOpLeftShiftAssign:
        case glslang::EOpRightShiftAssign:
            return true;
        default:
            return false;
    }
}

bool isRelational(TOperator op) {
    return op == glslang::EOpLessThan || op == glslang::EOpGreaterThan ||
           op == glslang::EOpLessThanEqual || op == glslang::EOpGreaterThanEqual;
}
const char* relationalFunction(TOperator op) {
    switch (op) {
        case glslang::EOpLessThan:
            return "lessThan";
        case glslang::EOpGreaterThan:
            return "greaterThan";
        case glslang::EOpLessThanEqual:
            return "lessThanEqual";
        default:
            return "greaterThanEqual";
    }
}

// A type as a declaration or a constructor writes it: "vec3", "float[3]".
std::string fullTypeName(const TType& t) {
    std::string s = typeName(t);
    if (t.isArray()) s += "[" + std::to_string(t.getOuterArraySize()) + "]";
    return s;
}
std::string arraySuffix(const TType& t) {
    return t.isArray() ? "[" + std::to_string(t.getOuterArraySize()) + "]" : std::string();
}

// A scalar, vector or matrix of float, int, uint or bool: what a probe records.
bool recordable(const TType& t) {
    if (t.isArray() || t.isStruct()) return false;
    const glslang::TBasicType b = t.getBasicType();
    return b == glslang::EbtFloat || b == glslang::EbtInt || b == glslang::EbtUint ||
           b == glslang::EbtBool;
}
int componentCount(const TType& t) {
    if (t.isMatrix()) return t.getMatrixCols() * t.getMatrixRows();
    return t.isVector() ? t.getVectorSize() : 1;
}

// A float as GLSL reads it back to the same float.
std::string floatText(double v) {
    const float f = static_cast<float>(v);
    if (std::isnan(f)) return "(0.0 / 0.0)";
    if (std::isinf(f)) return f > 0 ? "(1.0 / 0.0)" : "(-1.0 / 0.0)";
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(f));
    std::string s = buf;
    if (s.find_first_of(".e") == std::string::npos) s += ".0";
    if (s.find('e') != std::string::npos && s.find('.') == std::string::npos) {
        s.insert(s.find('e'), ".0");
    }
    return f < 0 ? "(" + s + ")" : s;
}

std::string storageText(const glslang::TQualifier& q, glslang::TStorageQualifier s) {
    std::string out;
    if (q.hasLocation()) out += "layout(location = " + std::to_string(q.layoutLocation) + ") ";
    if (q.flat) out += "flat ";
    if (q.nopersp) out += "noperspective ";
    if (q.centroid) out += "centroid ";
    switch (s) {
        case glslang::EvqVaryingIn:
            return out + "in ";
        case glslang::EvqVaryingOut:
            return out + "out ";
        case glslang::EvqUniform:
            return out + "uniform ";
        case glslang::EvqConst:
            return out + "const ";
        default:
            return out;
    }
}

class Printer {
  public:
    Printer(const StageTree& tree, const PrintOptions& o) : tree_(tree), o_(o) {}

    PrintedStage print() {
        PrintedStage out;
        TIntermAggregate* root = tree_.parsed().root()->getAsAggregate();
        if (root == nullptr) throw Unsupported("an empty program");
        collect(root);
        header();
        structs();
        globals();
        prototypes();
        const std::size_t helpersAt = lines_.size();
        for (TIntermAggregate* f : functions_) function(*f);
        wrapper();
        // The recorders go before the learner's functions, once the types they take are known.
        if (o_.record) insertRecorders(helpersAt);
        for (const auto& [origin, text] : lines_) {
            out.text += text;
            out.text += '\n';
            out.origins.push_back(origin);
        }
        out.sites = std::move(sites_);
        out.parameterTypes = std::move(parameterTypes_);
        for (TIntermSymbol* g : globals_) {
            out.globalTypes[g->getName().c_str()] = typeName(g->getType());
            if (g->getType().isArray()) {
                out.globalArraySizes[g->getName().c_str()] = g->getType().getOuterArraySize();
            }
        }
        out.warnings = std::move(warnings_);
        out.ok = true;
        return out;
    }

  private:
    bool es() const { return o_.dialect == Dialect::Es300; }
    bool fragment() const { return tree_.stage() == Stage::Fragment; }

    void emit(int origin, std::string text) { lines_.emplace_back(origin, std::move(text)); }
    std::string pad(int depth) const {
        return std::string(static_cast<std::size_t>(depth) * 4, ' ');
    }

    // The functions, the globals and their initializers, in the tree's order.
    void collect(TIntermAggregate* root) {
        for (TIntermNode* n : root->getSequence()) {
            TIntermAggregate* a = n->getAsAggregate();
            if (a != nullptr && a->getOp() == glslang::EOpFunction) {
                functions_.push_back(a);
            } else if (a != nullptr && a->getOp() == glslang::EOpLinkerObjects) {
                for (TIntermNode* s : a->getSequence()) {
                    if (TIntermSymbol* sym = s->getAsSymbolNode()) addGlobal(sym);
                }
            } else if (a != nullptr && a->getOp() == glslang::EOpSequence) {
                for (TIntermNode* s : a->getSequence()) globalInitializer(s);
            } else if (n != nullptr) {
                globalInitializer(n);
            }
        }
    }
    void globalInitializer(TIntermNode* n) {
        TIntermBinary* b = n->getAsBinaryNode();
        if (b == nullptr || b->getOp() != glslang::EOpAssign) return;
        TIntermSymbol* s = b->getLeft()->getAsSymbolNode();
        if (s == nullptr) return;
        addGlobal(s);
        initializers_[s->getId()] = b->getRight();
    }
    void addGlobal(TIntermSymbol* s) {
        for (TIntermSymbol* g : globals_) {
            if (g->getId() == s->getId()) return;
        }
        globals_.push_back(s);
        declared_[s->getId()] = declarationLine(s->getName().c_str());
    }
    // glslang keeps no line for a global's declaration: it is the first line that names it
    // outside a comment (GLSL declares before use).
    int declarationLine(const std::string& name) const {
        const std::string& text = tree_.text();
        int line = 1;
        bool blockComment = false;
        for (std::size_t i = 0; i < text.size(); ++i) {
            const char c = text[i];
            if (c == '\n') {
                ++line;
                continue;
            }
            if (blockComment) {
                if (c == '*' && i + 1 < text.size() && text[i + 1] == '/') blockComment = false;
                continue;
            }
            if (c == '/' && i + 1 < text.size() && text[i + 1] == '*') {
                blockComment = true;
                continue;
            }
            if (c == '/' && i + 1 < text.size() && text[i + 1] == '/') {
                while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
                continue;
            }
            const auto word = [](char w) {
                return std::isalnum(static_cast<unsigned char>(w)) || w == '_';
            };
            if (text.compare(i, name.size(), name) == 0 && (i == 0 || !word(text[i - 1])) &&
                (i + name.size() >= text.size() || !word(text[i + name.size()]))) {
                return line;
            }
            while (i + 1 < text.size() && word(c) && word(text[i + 1])) ++i;
        }
        return 0;
    }
    int declaredAt(const TIntermSymbol& s) const {
        auto it = declared_.find(s.getId());
        return it != declared_.end() ? it->second : 0;
    }
    static bool builtIn(const TIntermSymbol& s) {
        const std::string name = s.getName().c_str();
        return name.rfind("gl_", 0) == 0 ||
               s.getType().getQualifier().builtIn != glslang::EbvNone ||
               (name.rfind("anon@", 0) == 0 && s.getType().isStruct() &&
                !s.getType().getStruct()->empty() &&
                std::string((*s.getType().getStruct())[0].type->getFieldName().c_str())
                        .rfind("gl_", 0) == 0);
    }

    void header() {
        int versionLine = 1;
        const std::string& text = tree_.text();
        const std::size_t at = text.find("#version");
        if (at != std::string::npos) {
            versionLine += static_cast<int>(
                std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
        }
        if (es()) {
            emit(versionLine, "#version 300 es");
            emit(0, "precision highp float;");
            emit(0, "precision highp int;");
        } else {
            emit(versionLine, "#version 330 core");
        }
    }

    // Each struct type the program uses, members' structs first.
    void structs() {
        std::vector<const TType*> found;
        auto visit = [&](auto&& self, const TType& t) -> void {
            if (!t.isStruct() || t.getBasicType() == glslang::EbtBlock) return;
            for (const glslang::TTypeLoc& m : *t.getStruct()) self(self, *m.type);
            const std::string name = t.getTypeName().c_str();
            for (const TType* f : found) {
                if (name == f->getTypeName().c_str()) return;
            }
            found.push_back(&t);
        };
        for (TIntermSymbol* g : globals_) visit(visit, g->getType());
        SymbolWalk walk;
        for (TIntermAggregate* f : functions_) {
            visit(visit, f->getType());
            f->traverse(&walk);
        }
        for (const TType* t : walk.types) visit(visit, *t);
        for (const TType* t : found) {
            emit(0, "struct " + std::string(t->getTypeName().c_str()) + " {");
            for (const glslang::TTypeLoc& m : *t->getStruct()) {
                emit(m.loc.line, "    " + typeName(*m.type) + " " + m.type->getFieldName().c_str() +
                                     arraySuffix(*m.type) + ";");
            }
            emit(0, "};");
        }
    }

    void globals() {
        std::vector<TIntermSymbol*> sorted;
        for (TIntermSymbol* g : globals_) {
            if (!builtIn(*g)) sorted.push_back(g);
        }
        std::stable_sort(sorted.begin(), sorted.end(), [this](TIntermSymbol* a, TIntermSymbol* b) {
            return declaredAt(*a) < declaredAt(*b);
        });
        int fragmentOutputs = 0;
        for (TIntermSymbol* g : sorted) {
            fragmentOutputs += g->getQualifier().storage == glslang::EvqVaryingOut;
        }
        for (TIntermSymbol* g : sorted) {
            const TType& t = g->getType();
            const glslang::TQualifier& q = t.getQualifier();
            const std::string name = g->getName().c_str();
            if (t.getBasicType() == glslang::EbtBlock) {
                std::string packing;
                if (q.layoutPacking == glslang::ElpStd140) packing = "layout(std140) ";
                emit(declaredAt(*g),
                     packing + storageText(q, q.storage) + t.getTypeName().c_str() + " {");
                for (const glslang::TTypeLoc& m : *t.getStruct()) {
                    emit(m.loc.line, "    " + typeName(*m.type) + " " +
                                         m.type->getFieldName().c_str() + arraySuffix(*m.type) +
                                         ";");
                }
                emit(declaredAt(*g),
                     name.rfind("anon@", 0) == 0 ? "};" : "} " + name + arraySuffix(t) + ";");
                continue;
            }
            std::string qualifiers = storageText(q, q.storage);
            // The colour is output 0 beside the trace's outputs (ES needs every location then).
            if (fragment() && q.storage == glslang::EvqVaryingOut && !q.hasLocation() &&
                fragmentOutputs == 1 && (o_.record || o_.passThrough)) {
                qualifiers = "layout(location = 0) " + qualifiers;
            }
            std::string decl = qualifiers + typeName(t) + " " + name + arraySuffix(t);
            // A const's value, and a uniform's initializer, are kept as glslang folded them.
            if (!g->getConstArray().empty() && es() && q.storage == glslang::EvqUniform) {
                warnings_.push_back("uniform " + name + "'s initializer (" +
                                    constant(t, g->getConstArray()) +
                                    ") is left out: GLSL ES has none, so it starts at 0");
            } else if (!g->getConstArray().empty()) {
                decl += " = " + constant(t, g->getConstArray());
            } else if (auto it = initializers_.find(g->getId()); it != initializers_.end()) {
                decl += " = " + expr(it->second);
            }
            emit(declaredAt(*g), decl + ";");
        }
        if (o_.record) {
            emit(0, "uniform int _plBase;");
            emit(0, "int _plN = 0;");
            emit(0, "float _plS[" + std::to_string(kTraceSlots) + "];");
        }
        if (o_.record && fragment()) {
            for (int k = 1; k <= kTraceVec4s; ++k) {
                emit(0, "layout(location = " + std::to_string(k) + ") out vec4 _plOut" +
                            std::to_string(k) + ";");
            }
        }
        if (o_.record && !fragment()) {
            for (int k = 0; k < kTraceVec4s; ++k)
                emit(0, "out vec4 _plV" + std::to_string(k) + ";");
            emit(0, "uniform vec3 " + std::string(kCornerUniform) + ";");
            emit(0, "uniform int " + std::string(kCornerOnUniform) + ";");
            emit(0, "out float _plW;");
        }
        if (o_.passThrough) {
            for (int k = 0; k < kTraceVec4s; ++k) emit(0, "in vec4 _plV" + std::to_string(k) + ";");
            emit(0, "in float _plW;");
            for (int k = 1; k <= kTraceVec4s; ++k) {
                emit(0, "layout(location = " + std::to_string(k) + ") out vec4 _plOut" +
                            std::to_string(k) + ";");
            }
        }
    }

    std::string parameters(const TIntermAggregate& f, bool withNames) {
        std::string s;
        const auto& seq = f.getSequence();
        if (seq.empty()) return s;
        TIntermAggregate* params = seq[0]->getAsAggregate();
        if (params == nullptr) return s;
        for (TIntermNode* p : params->getSequence()) {
            TIntermSymbol* sym = p->getAsSymbolNode();
            if (sym == nullptr) continue;
            if (!s.empty()) s += ", ";
            switch (sym->getQualifier().storage) {
                case glslang::EvqOut:
                    s += "out ";
                    break;
                case glslang::EvqInOut:
                    s += "inout ";
                    break;
                case glslang::EvqConstReadOnly:
                    s += "const in ";
                    break;
                default:
                    break;
            }
            s += typeName(sym->getType());
            if (withNames) s += std::string(" ") + sym->getName().c_str();
            s += arraySuffix(sym->getType());
        }
        return s;
    }
    std::string printedName(const TIntermAggregate& f) const {
        const std::string name = functionName(f);
        return name == "main" && (o_.record || o_.passThrough) ? "_plMain" : name;
    }

    void prototypes() {
        for (TIntermAggregate* f : functions_) {
            if (functionName(*f) == "main") continue;
            emit(f->getLoc().line, fullTypeName(f->getType()) + " " + printedName(*f) + "(" +
                                       parameters(*f, false) + ");");
        }
    }

    // Locals are declared as their function starts (glslang's tree keeps no declarations), each
    // under a name of its own where two scopes share one.
    void declareLocals(const TIntermAggregate& f, int line) {
        SymbolWalk walk;
        const_cast<TIntermAggregate&>(f).traverse(&walk);
        std::set<long long> params;
        if (!f.getSequence().empty()) {
            if (TIntermAggregate* p = f.getSequence()[0]->getAsAggregate()) {
                for (TIntermNode* n : p->getSequence()) {
                    if (TIntermSymbol* s = n->getAsSymbolNode()) {
                        params.insert(s->getId());
                        used_.insert(s->getName().c_str());
                    }
                }
            }
        }
        for (TIntermSymbol* s : walk.symbols) {
            const glslang::TStorageQualifier q = s->getQualifier().storage;
            if (q != glslang::EvqTemporary && q != glslang::EvqConst) continue;
            if (params.count(s->getId()) != 0 || names_.count(s->getId()) != 0) continue;
            std::string name = s->getName().c_str();
            bool global = false;
            for (TIntermSymbol* g : globals_) global = global || g->getId() == s->getId();
            if (global) continue;
            if (q == glslang::EvqConst && s->getConstArray().empty()) continue;
            std::string unique = name;
            for (int k = 2; used_.count(unique) != 0 || globalNamed(unique); ++k) {
                unique = name + "_" + std::to_string(k);
            }
            used_.insert(unique);
            names_[s->getId()] = unique;
            std::string decl = pad(1);
            if (q == glslang::EvqConst) {
                decl += "const " + typeName(s->getType()) + " " + unique +
                        arraySuffix(s->getType()) + " = " +
                        constant(s->getType(), s->getConstArray());
            } else {
                decl += typeName(s->getType()) + " " + unique + arraySuffix(s->getType());
            }
            emit(line, decl + ";");
        }
    }
    bool isOutput(const std::string& n) const {
        for (TIntermSymbol* g : globals_) {
            if (n == g->getName().c_str() && g->getQualifier().storage == glslang::EvqVaryingOut) {
                return true;
            }
        }
        return false;
    }
    bool globalNamed(const std::string& n) const {
        for (TIntermSymbol* g : globals_) {
            if (n == g->getName().c_str()) return true;
        }
        return false;
    }

    void function(const TIntermAggregate& f) {
        function_ = functionName(f);
        std::vector<std::string>& types = parameterTypes_[function_];
        types.clear();
        if (!f.getSequence().empty()) {
            if (TIntermAggregate* params = f.getSequence()[0]->getAsAggregate()) {
                for (TIntermNode* p : params->getSequence()) {
                    if (TIntermSymbol* sym = p->getAsSymbolNode()) {
                        types.push_back(typeName(sym->getType()));
                    }
                }
            }
        }
        returnType_ = &f.getType();
        used_.clear();
        emit(f.getLoc().line,
             fullTypeName(f.getType()) + " " + printedName(f) + "(" + parameters(f, true) + ") {");
        declareLocals(f, f.getLoc().line);
        if (o_.record && function_ == "main") recordInputs(f.getLoc().line);
        const auto& seq = f.getSequence();
        if (seq.size() > 1 && seq[1] != nullptr) {
            TIntermAggregate* body = seq[1]->getAsAggregate();
            if (body != nullptr && body->getOp() == glslang::EOpSequence) {
                for (TIntermNode* s : body->getSequence()) statement(s, 1);
            } else {
                statement(seq[1], 1);
            }
        }
        emit(0, "}");
    }

    // The inputs as main starts: what the fragment receives, the vertex's attributes (at the
    // pixel, interpolated: the point of the surface the program draws there).
    void recordInputs(int line) {
        for (TIntermSymbol* g : globals_) {
            const TType& t = g->getType();
            if (t.getQualifier().storage != glslang::EvqVaryingIn || builtIn(*g) ||
                !recordable(t)) {
                continue;
            }
            Site s;
            s.kind = Site::Kind::Input;
            s.line = declaredAt(*g);
            s.column = 0;
            s.target = s.root = g->getName().c_str();
            s.type = typeName(t);
            s.components = componentCount(t);
            s.function = "main";
            s.op = "in";
            const int id = addSite(std::move(s), t);
            emit(line, pad(1) + "_plR(" + std::to_string(id) + ", " + g->getName().c_str() + ");");
        }
    }

    int addSite(Site s, const TType& t) {
        if (s.kind != Site::Kind::Input) {
            for (const std::string& r : controlReads_) {
                if (std::find(s.reads.begin(), s.reads.end(), r) == s.reads.end())
                    s.reads.push_back(r);
            }
        }
        sites_.push_back(std::move(s));
        recorderTypes_.insert(typeName(t));
        return static_cast<int>(sites_.size()) - 1;
    }

    void statement(TIntermNode* n, int depth) {
        if (n == nullptr) return;
        const int line = n->getLoc().line;
        // A block, or a declaration's initializers: with the locals declared as the function
        // starts (under names of their own), its braces change nothing and are left out.
        if (TIntermAggregate* a = n->getAsAggregate();
            a != nullptr && a->getOp() == glslang::EOpSequence) {
            for (TIntermNode* s : a->getSequence()) statement(s, depth);
            return;
        }
        if (TIntermBranch* b = n->getAsBranchNode()) {
            switch (b->getFlowOp()) {
                case glslang::EOpKill:
                    emit(line, pad(depth) + "discard;");
                    return;
                case glslang::EOpBreak:
                    emit(line, pad(depth) + "break;");
                    return;
                case glslang::EOpContinue:
                    emit(line, pad(depth) + "continue;");
                    return;
                case glslang::EOpReturn:
                    emit(line, pad(depth) + returnText(b));
                    return;
                default:
                    throw Unsupported("switch statements");
            }
        }
        if (TIntermLoop* l = n->getAsLoopNode()) {
            const std::string test = l->getTest() != nullptr ? expr(l->getTest()) : "true";
            if (l->testFirst()) {
                const std::string terminal =
                    l->getTerminal() != nullptr ? expr(l->getTerminal()) : "";
                emit(line, pad(depth) + "for (; " + test + "; " + terminal + ") {");
                body(l->getBody(), depth + 1);
                emit(0, pad(depth) + "}");
            } else {
                emit(line, pad(depth) + "do {");
                body(l->getBody(), depth + 1);
                emit(line, pad(depth) + "} while (" + test + ");");
            }
            return;
        }
        if (TIntermSelection* s = n->getAsSelectionNode();
            s != nullptr && s->getBasicType() == glslang::EbtVoid) {
            emit(line, pad(depth) + "if (" + expr(s->getCondition()) + ") {");
            // What each branch sets depends on the condition's values too (a wrong theta puts
            // the fragment on the wrong side of the cut-off).
            const std::size_t held = controlReads_.size();
            for (const std::string& r : readsOf(s->getCondition())) controlReads_.push_back(r);
            body(s->getTrueBlock(), depth + 1);
            if (s->getFalseBlock() != nullptr) {
                emit(0, pad(depth) + "} else {");
                body(s->getFalseBlock(), depth + 1);
            }
            controlReads_.resize(held);
            emit(0, pad(depth) + "}");
            return;
        }
        if (n->getAsSwitchNode() != nullptr) throw Unsupported("switch statements");
        if (TIntermTyped* t = n->getAsTyped()) {
            emit(line, pad(depth) + expr(t) + ";");
            return;
        }
        throw Unsupported("a statement of a kind the printer does not know");
    }
    void body(TIntermNode* n, int depth) {
        if (n == nullptr) return;
        TIntermAggregate* a = n->getAsAggregate();
        if (a != nullptr && a->getOp() == glslang::EOpSequence) {
            for (TIntermNode* s : a->getSequence()) statement(s, depth);
        } else {
            statement(n, depth);
        }
    }

    std::string returnText(TIntermBranch* b) {
        if (b->getExpression() == nullptr) return "return;";
        const bool outer = std::exchange(inValue_, inValue_ || o_.record);
        std::string value = expr(b->getExpression());
        inValue_ = outer;
        if (o_.record && function_ != "main" && recordable(*returnType_)) {
            Site s;
            s.kind = Site::Kind::Return;
            s.line = b->getLoc().line;
            s.column = b->getLoc().column;
            s.root = function_ + "()";
            s.target = "return of " + function_ + "()";
            s.type = typeName(*returnType_);
            s.components = componentCount(*returnType_);
            s.function = function_;
            s.op = "return";
            s.reads = readsOf(b->getExpression());
            const int id = addSite(std::move(s), *returnType_);
            value = "_plR(" + std::to_string(id) + ", " + value + ")";
        }
        return "return " + value + ";";
    }

    // The variables and functions an expression reads.
    std::vector<std::string> readsOf(TIntermTyped* e) {
        SymbolWalk walk;
        e->traverse(&walk);
        std::vector<std::string> out;
        auto add = [&](const std::string& s) {
            if (std::find(out.begin(), out.end(), s) == out.end()) out.push_back(s);
        };
        for (TIntermSymbol* s : walk.symbols) add(symbolName(*s));
        for (const std::string& f : walk.calls) add(f + "()");
        return out;
    }

    std::string symbolName(const TIntermSymbol& s) const {
        if (auto it = names_.find(s.getId()); it != names_.end()) return it->second;
        return s.getName().c_str();
    }

    // The root variable an l-value sets.
    std::string lvalueRoot(TIntermTyped* n) {
        if (TIntermSymbol* s = n->getAsSymbolNode()) return symbolName(*s);
        if (TIntermBinary* b = n->getAsBinaryNode()) {
            if (b->getOp() == glslang::EOpIndexDirectStruct) {
                TIntermSymbol* s = b->getLeft()->getAsSymbolNode();
                if (s != nullptr && std::string(s->getName().c_str()).rfind("anon@", 0) == 0) {
                    return expr(b);  // gl_Position
                }
            }
            return lvalueRoot(b->getLeft());
        }
        return "(expression)";
    }

    // The printer's parentheses around a whole argument left out, as a learner writes it:
    // "normalize((lightPos - FragPos))" is "normalize(lightPos - FragPos)".
    static std::string withoutArgumentParentheses(const std::string& text) {
        std::vector<int> match(text.size(), -1);
        std::vector<std::size_t> open;
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (text[i] == '(') open.push_back(i);
            if (text[i] == ')' && !open.empty()) {
                match[open.back()] = static_cast<int>(i);
                open.pop_back();
            }
        }
        std::vector<bool> drop(text.size(), false);
        for (std::size_t i = 1; i < text.size(); ++i) {
            if (text[i] != '(' || match[i] < 0) continue;
            const std::size_t close = static_cast<std::size_t>(match[i]);
            const bool starts = text[i - 1] == '(' || (i >= 2 && text.compare(i - 2, 2, ", ") == 0);
            const bool ends =
                close + 1 < text.size() && (text[close + 1] == ')' || text[close + 1] == ',');
            if (starts && ends) drop[i] = drop[close] = true;
        }
        std::string out;
        for (std::size_t i = 0; i < text.size(); ++i) {
            if (!drop[i]) out += text[i];
        }
        return out;
    }

    // A built-in's value inside a recorded assignment or return, recorded as a part: its text
    // the learner's expression as printed without the probes.
    std::string part(TIntermTyped* n, std::string printed) {
        // Floats and vectors only: a matrix on the way (inverse(model)) is no quantity of the
        // chapter's, its product with a vector is.
        const TType& t = n->getType();
        if (!o_.record || !inValue_ || function_.empty() || !recordable(t) || t.isMatrix() ||
            t.getBasicType() != glslang::EbtFloat) {
            return printed;
        }
        Site s;
        s.kind = Site::Kind::Part;
        s.line = n->getLoc().line;
        s.column = n->getLoc().column;
        const bool record = std::exchange(o_.record, false);
        s.target = withoutArgumentParentheses(expr(n));
        o_.record = record;
        s.type = typeName(n->getType());
        s.components = componentCount(n->getType());
        s.function = function_;
        s.op = "part";
        s.reads = readsOf(n);
        const int id = addSite(std::move(s), n->getType());
        return "_plR(" + std::to_string(id) + ", " + printed + ")";
    }

    std::string expr(TIntermTyped* n) {
        if (TIntermSymbol* s = n->getAsSymbolNode()) return symbolName(*s);
        if (TIntermConstantUnion* c = n->getAsConstantUnion()) {
            return constant(c->getType(), c->getConstArray());
        }
        if (TIntermBinary* b = n->getAsBinaryNode()) return binary(b);
        if (TIntermUnary* u = n->getAsUnaryNode()) return unary(u);
        if (TIntermAggregate* a = n->getAsAggregate()) return aggregate(a);
        if (TIntermSelection* s = n->getAsSelectionNode()) {
            TIntermTyped* t =
                s->getTrueBlock() != nullptr ? s->getTrueBlock()->getAsTyped() : nullptr;
            TIntermTyped* f =
                s->getFalseBlock() != nullptr ? s->getFalseBlock()->getAsTyped() : nullptr;
            if (t == nullptr || f == nullptr) throw Unsupported("a conditional expression");
            return "(" + expr(s->getCondition()) + " ? " + expr(t) + " : " + expr(f) + ")";
        }
        throw Unsupported("an expression of a kind the printer does not know");
    }

    std::string binary(TIntermBinary* b) {
        const TOperator op = b->getOp();
        switch (op) {
            case glslang::EOpIndexDirect:
            case glslang::EOpIndexIndirect:
                return expr(b->getLeft()) + "[" + expr(b->getRight()) + "]";
            case glslang::EOpIndexDirectStruct: {
                const glslang::TTypeList& members = *b->getLeft()->getType().getStruct();
                const int i = b->getRight()->getAsConstantUnion()->getConstArray()[0].getIConst();
                const std::string member =
                    members[static_cast<std::size_t>(i)].type->getFieldName().c_str();
                TIntermSymbol* s = b->getLeft()->getAsSymbolNode();
                if (s != nullptr && std::string(s->getName().c_str()).rfind("anon@", 0) == 0)
                    return member;
                return expr(b->getLeft()) + "." + member;
            }
            case glslang::EOpVectorSwizzle: {
                static const char kXyzw[] = "xyzw";
                std::string swizzle;
                if (TIntermAggregate* seq = b->getRight()->getAsAggregate()) {
                    for (TIntermNode* c : seq->getSequence()) {
                        swizzle +=
                            kXyzw[c->getAsConstantUnion()->getConstArray()[0].getIConst() & 3];
                    }
                }
                return expr(b->getLeft()) + "." + swizzle;
            }
            case glslang::EOpComma:
                return "(" + expr(b->getLeft()) + ", " + expr(b->getRight()) + ")";
            case glslang::EOpMod:
                if (b->getBasicType() == glslang::EbtFloat) {
                    return "mod(" + expr(b->getLeft()) + ", " + expr(b->getRight()) + ")";
                }
                return "(" + expr(b->getLeft()) + " % " + expr(b->getRight()) + ")";
            default:
                break;
        }
        if (isRelational(op) && b->getType().isVector()) {
            return std::string(relationalFunction(op)) + "(" + expr(b->getLeft()) + ", " +
                   expr(b->getRight()) + ")";
        }
        if (const char* name = builtinName(op)) {
            return part(
                b, std::string(name) + "(" + expr(b->getLeft()) + ", " + expr(b->getRight()) + ")");
        }
        const char* text = infix(op);
        if (text == nullptr) throw Unsupported("an operator the printer does not know");
        if (!isAssignment(op)) {
            return "(" + expr(b->getLeft()) + " " + text + " " + expr(b->getRight()) + ")";
        }
        const bool recorded =
            o_.record && !function_.empty() && recordable(b->getLeft()->getType());
        const std::string left = expr(b->getLeft());
        const bool outer = std::exchange(inValue_, inValue_ || recorded);
        const std::string right = expr(b->getRight());
        inValue_ = outer;
        const std::string written = left + " " + text + " " + right;
        if (!recorded) return "(" + written + ")";
        Site s;
        s.kind = Site::Kind::Assignment;
        s.line = b->getLoc().line;
        s.column = b->getLoc().column;
        s.target = expr(b->getLeft());
        s.root = lvalueRoot(b->getLeft());
        s.type = typeName(b->getLeft()->getType());
        s.components = componentCount(b->getLeft()->getType());
        s.function = function_;
        s.op = text;
        s.reads = readsOf(b->getRight());
        if (op != glslang::EOpAssign) s.reads.insert(s.reads.begin(), s.root);
        s.output = s.root.rfind("gl_", 0) == 0 || isOutput(s.root);
        // An index read by the l-value (a[i] = ...) is read too.
        if (!b->getLeft()->getAsSymbolNode()) {
            for (const std::string& r : readsOf(b->getLeft())) {
                if (r != s.root && std::find(s.reads.begin(), s.reads.end(), r) == s.reads.end()) {
                    s.reads.push_back(r);
                }
            }
        }
        const int id = addSite(std::move(s), b->getLeft()->getType());
        return "_plR(" + std::to_string(id) + ", " + written + ")";
    }

    std::string unary(TIntermUnary* u) {
        const TOperator op = u->getOp();
        const std::string x = expr(u->getOperand());
        switch (op) {
            case glslang::EOpNegative:
                return "(-" + x + ")";
            case glslang::EOpLogicalNot:
                return "(!" + x + ")";
            case glslang::EOpBitwiseNot:
                return "(~" + x + ")";
            case glslang::EOpPostIncrement:
                return "(" + x + "++)";
            case glslang::EOpPostDecrement:
                return "(" + x + "--)";
            case glslang::EOpPreIncrement:
                return "(++" + x + ")";
            case glslang::EOpPreDecrement:
                return "(--" + x + ")";
            case glslang::EOpArrayLength:
                return x + ".length()";
            default:
                break;
        }
        if (op >= glslang::EOpConvInt8ToBool && op <= glslang::EOpConvDoubleToFloat) {
            // The conversion GLSL 330 makes unasked, written out (GLSL ES makes none).
            return typeName(u->getType()) + "(" + x + ")";
        }
        if (const char* name = builtinName(op)) return part(u, std::string(name) + "(" + x + ")");
        throw Unsupported("a function the printer does not know");
    }

    std::string arguments(TIntermAggregate* a) {
        std::string s;
        for (TIntermNode* n : a->getSequence()) {
            if (!s.empty()) s += ", ";
            s += expr(n->getAsTyped());
        }
        return s;
    }

    std::string aggregate(TIntermAggregate* a) {
        const TOperator op = a->getOp();
        if (op == glslang::EOpFunctionCall) {
            const std::string name = functionName(*a);
            return (name == "main" && (o_.record || o_.passThrough) ? "_plMain" : name) + "(" +
                   arguments(a) + ")";
        }
        if (op == glslang::EOpComma) {
            std::string s;
            for (TIntermNode* n : a->getSequence())
                s += (s.empty() ? "" : ", ") + expr(n->getAsTyped());
            return "(" + s + ")";
        }
        if (op > glslang::EOpConstructGuardStart && op < glslang::EOpConstructGuardEnd) {
            return fullTypeName(a->getType()) + "(" + arguments(a) + ")";
        }
        if (isRelational(op)) return std::string(relationalFunction(op)) + "(" + arguments(a) + ")";
        if (const char* name = builtinName(op)) {
            return part(a, std::string(name) + "(" + arguments(a) + ")");
        }
        if (op == glslang::EOpSequence) throw Unsupported("a block inside an expression");
        throw Unsupported("a function the printer does not know");
    }

    // A constant of type t from glslang's folded components (a matrix by columns).
    std::string constant(const TType& t, const glslang::TConstUnionArray& c) {
        int at = 0;
        return constantAt(t, c, at);
    }
    std::string constantAt(const TType& t, const glslang::TConstUnionArray& c, int& at) {
        if (t.isArray()) {
            TType element(t, 0);
            std::string s;
            for (int i = 0; i < t.getOuterArraySize(); ++i)
                s += (i ? ", " : "") + constantAt(element, c, at);
            return fullTypeName(t) + "(" + s + ")";
        }
        if (t.isStruct()) {
            std::string s;
            for (const glslang::TTypeLoc& m : *t.getStruct()) {
                s += (s.empty() ? "" : ", ") + constantAt(*m.type, c, at);
            }
            return typeName(t) + "(" + s + ")";
        }
        const int n = componentCount(t);
        std::string s;
        for (int i = 0; i < n; ++i) {
            if (at >= c.size()) throw Unsupported("a constant the printer cannot read");
            const glslang::TConstUnion& u = c[at++];
            std::string v;
            switch (u.getType()) {
                case glslang::EbtFloat:
                case glslang::EbtDouble:
                    v = floatText(u.getDConst());
                    break;
                case glslang::EbtInt:
                    v = u.getIConst() < 0 ? "(" + std::to_string(u.getIConst()) + ")"
                                          : std::to_string(u.getIConst());
                    break;
                case glslang::EbtUint:
                    v = std::to_string(u.getUConst()) + "u";
                    break;
                case glslang::EbtBool:
                    v = u.getBConst() ? "true" : "false";
                    break;
                default:
                    throw Unsupported("a constant the printer cannot read");
            }
            s += (i ? ", " : "") + v;
        }
        return n == 1 ? s : typeName(t) + "(" + s + ")";
    }

    // main as phonglab's: the learner's main, then the trace out as the stage's.
    void wrapper() {
        if (!o_.record && !o_.passThrough) return;
        emit(0, "void main() {");
        if (o_.record) {
            emit(0, "    for (int k = 0; k < " + std::to_string(kTraceSlots) +
                        "; ++k) _plS[k] = 0.0;");
        }
        emit(0, "    _plMain();");
        // One corner's values: the selected corner's weight is its barycentric at the pixel,
        // the others' 0, so the pixel receives weight * value and the weight, and divides.
        if (o_.record && !fragment()) {
            std::string position = "vec3(0.0)";
            for (TIntermSymbol* g : globals_) {
                const TType& t = g->getType();
                if (t.getQualifier().storage != glslang::EvqVaryingIn || t.isArray() ||
                    std::string(g->getName().c_str()) != "aPos" || !t.isVector() ||
                    t.getBasicType() != glslang::EbtFloat) {
                    continue;
                }
                position = t.getVectorSize() == 2   ? "vec3(aPos, 0.0)"
                           : t.getVectorSize() == 3 ? "aPos"
                                                    : "aPos.xyz";
            }
            emit(0, "    vec3 _plD = " + position + " - " + kCornerUniform + ";");
            emit(0, "    _plW = " + std::string(kCornerOnUniform) +
                        " == 0 || dot(_plD, _plD) <= 1e-10 * max(1.0, dot(" + kCornerUniform +
                        ", " + kCornerUniform + ")) ? 1.0 : 0.0;");
        }
        auto slot = [&](int f) {
            if (o_.passThrough) return std::string();
            return f == 0 ? std::string("float(_plN)") : "_plS[" + std::to_string(f - 1) + "]";
        };
        for (int k = 0; k < kTraceVec4s; ++k) {
            std::string v;
            if (o_.passThrough) {
                v = "_plV" + std::to_string(k) + " / _plW";
            } else {
                v = "vec4(" + slot(4 * k) + ", " + slot(4 * k + 1) + ", " + slot(4 * k + 2) + ", " +
                    slot(4 * k + 3) + ")";
                if (!fragment()) v = "_plW * " + v;
            }
            const std::string out =
                fragment() ? "_plOut" + std::to_string(k + 1) : "_plV" + std::to_string(k);
            emit(0, "    " + out + " = " + v + ";");
        }
        emit(0, "}");
    }

    // The probes: _plR(site, value) records the site and the value's floats and returns it.
    void insertRecorders(std::size_t at) {
        std::vector<std::pair<int, std::string>> r;
        r.emplace_back(0, "void _plPut(float v) {");
        r.emplace_back(0, "    int k = _plN - _plBase;");
        r.emplace_back(0,
                       "    if (k >= 0 && k < " + std::to_string(kTraceSlots) + ") _plS[k] = v;");
        r.emplace_back(0, "    if (_plN < " + std::to_string(kTraceLimit) + ") _plN += 1;");
        r.emplace_back(0, "}");
        for (const std::string& t : recorderTypes_) {
            std::string body;
            const bool matrix = t.find("mat") != std::string::npos;
            const bool isBool = t[0] == 'b';
            const int n =
                t == "float" || t == "int" || t == "uint" || t == "bool"
                    ? 1
                    : (matrix ? (t.size() > 4 && t[4] == 'x' ? (t[3] - '0') * (t[5] - '0')
                                                             : (t[3] - '0') * (t[3] - '0'))
                              : t.back() - '0');
            auto component = [&](int i) {
                if (n == 1) return std::string("v");
                if (matrix) {
                    const int rows = t.size() > 4 && t[4] == 'x' ? t[5] - '0' : t[3] - '0';
                    return "v[" + std::to_string(i / rows) + "][" + std::to_string(i % rows) + "]";
                }
                return "v[" + std::to_string(i) + "]";
            };
            for (int i = 0; i < n; ++i) {
                const std::string c = component(i);
                body += isBool ? " _plPut(" + c + " ? 1.0 : 0.0);" : " _plPut(float(" + c + "));";
            }
            r.emplace_back(
                0, t + " _plR(int s, " + t + " v) { _plPut(float(s));" + body + " return v; }");
        }
        lines_.insert(lines_.begin() + static_cast<std::ptrdiff_t>(at), r.begin(), r.end());
    }

    // Every symbol (first use first), every type and every user function call of a subtree.
    struct SymbolWalk : glslang::TIntermTraverser {
        std::vector<TIntermSymbol*> symbols;
        std::vector<const TType*> types;
        std::vector<std::string> calls;
        std::set<long long> seen;
        void visitSymbol(TIntermSymbol* s) override {
            types.push_back(&s->getType());
            if (seen.insert(s->getId()).second) symbols.push_back(s);
        }
        bool visitAggregate(glslang::TVisit v, TIntermAggregate* a) override {
            if (v == glslang::EvPreVisit && a->getOp() == glslang::EOpFunctionCall) {
                const std::string f = functionName(*a);
                if (std::find(calls.begin(), calls.end(), f) == calls.end()) calls.push_back(f);
            }
            if (a->getOp() == glslang::EOpConstructStruct) types.push_back(&a->getType());
            return true;
        }
    };

    const StageTree& tree_;
    PrintOptions o_;
    std::vector<std::pair<int, std::string>> lines_;
    std::vector<TIntermAggregate*> functions_;
    std::vector<TIntermSymbol*> globals_;
    std::map<long long, TIntermTyped*> initializers_;
    std::map<long long, std::string> names_;  // locals renamed where names repeat
    std::map<long long, int> declared_;       // each global's line
    std::set<std::string> used_;              // the current function's names
    std::string function_;
    const TType* returnType_ = nullptr;
    bool inValue_ = false;  // printing the value of a recorded assignment or return
    std::vector<Site> sites_;
    std::map<std::string, std::vector<std::string>> parameterTypes_;
    // The variables the conditions of the if statements around the statement being printed read.
    std::vector<std::string> controlReads_;
    std::vector<std::string> warnings_;
    std::set<std::string> recorderTypes_;
};

}  // namespace

PrintedStage printStage(const StageTree& tree, const PrintOptions& options) {
    PrintedStage out;
    if (!tree.ok()) {
        out.error = "the stage does not compile";
        return out;
    }
    try {
        const PoolScope pool;
        return Printer(tree, options).print();
    } catch (const Unsupported& e) {
        out.error = e.what();
        return out;
    }
}

}  // namespace phonglab::glsl
