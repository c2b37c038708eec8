// glslang's front end and a walk of its tree for the assignments.
#include "glsl/glsl_tree.h"

#include <mutex>

#include <glslang/Public/ResourceLimits.h>

#include "glsl/stage_tree.h"

namespace phonglab::glsl {

namespace {

// glslang's process-wide tables, made once (InitializeProcess is not to be raced).
void initializeOnce() {
    static std::once_flag once;
    std::call_once(once, [] { glslang::InitializeProcess(); });
}

}  // namespace

// The GLSL spelling of a type: "float", "vec3", "mat3", "ivec2", "bool", a struct's name.
std::string typeName(const glslang::TType& t) {
    if (t.isStruct()) return std::string(t.getTypeName().c_str());
    // Built a character at a time: GCC 12 warns (-Wrestrict, falsely) on this function's
    // strings made with operator+.
    const char* scalar = nullptr;
    const char* prefix = "";
    switch (t.getBasicType()) {
        case glslang::EbtFloat:
            scalar = "float";
            break;
        case glslang::EbtDouble:
            scalar = "double";
            prefix = "d";
            break;
        case glslang::EbtInt:
            scalar = "int";
            prefix = "i";
            break;
        case glslang::EbtUint:
            scalar = "uint";
            prefix = "u";
            break;
        case glslang::EbtBool:
            scalar = "bool";
            prefix = "b";
            break;
        default:
            return std::string(t.getBasicTypeString().c_str());
    }
    // Sizes are 2 to 4: one digit each.
    std::string out(prefix);
    if (t.isMatrix()) {
        const int c = t.getMatrixCols(), r = t.getMatrixRows();
        out.append("mat");
        out.push_back(static_cast<char>('0' + c));
        if (c != r) {
            out.push_back('x');
            out.push_back(static_cast<char>('0' + r));
        }
        return out;
    }
    if (t.isVector()) {
        out.append("vec");
        out.push_back(static_cast<char>('0' + t.getVectorSize()));
        return out;
    }
    return scalar;
}

std::string functionName(const glslang::TIntermAggregate& f) {
    const std::string mangled = f.getName().c_str();
    return mangled.substr(0, mangled.find('('));
}

namespace {

// The name of what an l-value sets, as the learner writes it.
std::string lvalueName(glslang::TIntermTyped* n) {
    if (glslang::TIntermSymbol* s = n->getAsSymbolNode()) return std::string(s->getName().c_str());
    glslang::TIntermBinary* b = n->getAsBinaryNode();
    if (b == nullptr) return "(expression)";
    const std::string left = lvalueName(b->getLeft());
    glslang::TIntermConstantUnion* k = b->getRight()->getAsConstantUnion();
    switch (b->getOp()) {
        case glslang::EOpIndexDirectStruct: {
            const glslang::TTypeList& members = *b->getLeft()->getType().getStruct();
            const int i = k->getConstArray()[0].getIConst();
            const std::string member = members[i].type->getFieldName().c_str();
            // A block without an instance name (gl_PerVertex's gl_Position): glslang calls it
            // "anon@N"; the learner writes the member alone.
            if (left.rfind("anon@", 0) == 0) return member;
            return left + "." + member;
        }
        case glslang::EOpIndexDirect:
            return left + "[" + std::to_string(k->getConstArray()[0].getIConst()) + "]";
        case glslang::EOpIndexIndirect:
            return left + "[i]";
        case glslang::EOpVectorSwizzle: {
            static const char kXyzw[] = "xyzw";
            std::string swizzle;
            glslang::TIntermAggregate* seq = b->getRight()->getAsAggregate();
            if (seq != nullptr) {
                for (TIntermNode* c : seq->getSequence()) {
                    const int i = c->getAsConstantUnion()->getConstArray()[0].getIConst();
                    swizzle += kXyzw[i & 3];
                }
            }
            return left + "." + swizzle;
        }
        default:
            return left;
    }
}

const char* opText(glslang::TOperator op) {
    switch (op) {
        case glslang::EOpAssign:
            return "=";
        case glslang::EOpAddAssign:
            return "+=";
        case glslang::EOpSubAssign:
            return "-=";
        case glslang::EOpDivAssign:
            return "/=";
        case glslang::EOpMulAssign:
        case glslang::EOpVectorTimesMatrixAssign:
        case glslang::EOpVectorTimesScalarAssign:
        case glslang::EOpMatrixTimesScalarAssign:
        case glslang::EOpMatrixTimesMatrixAssign:
            return "*=";
        default:
            return nullptr;
    }
}

class AssignmentWalk : public glslang::TIntermTraverser {
  public:
    explicit AssignmentWalk(std::vector<Assignment>& out) : out_(out) {}

    bool visitAggregate(glslang::TVisit visit, glslang::TIntermAggregate* n) override {
        if (n->getOp() == glslang::EOpFunction && visit == glslang::EvPreVisit) {
            function_ = functionName(*n);
        }
        return true;
    }

    bool visitBinary(glslang::TVisit visit, glslang::TIntermBinary* n) override {
        if (visit != glslang::EvPreVisit) return true;
        const char* op = opText(n->getOp());
        // Globals' initializers run before main, in no function of the learner's.
        if (op == nullptr || function_.empty()) return true;
        Assignment a;
        a.line = n->getLoc().line;
        a.column = n->getLoc().column;
        a.target = lvalueName(n->getLeft());
        a.type = typeName(n->getLeft()->getType());
        a.function = function_;
        a.op = op;
        out_.push_back(std::move(a));
        return true;
    }

  private:
    std::vector<Assignment>& out_;
    std::string function_;
};

}  // namespace

StageTree::StageTree() : parsed_(std::make_unique<Parsed>()) {}
StageTree::~StageTree() = default;
StageTree::StageTree(StageTree&&) noexcept = default;
StageTree& StageTree::operator=(StageTree&&) noexcept = default;

StageTree StageTree::parse(Stage stage, std::string_view name, const std::string& text) {
    initializeOnce();
    StageTree t;
    t.stage_ = stage;
    t.text_ = text;
    const EShLanguage language = stage == Stage::Vertex ? EShLangVertex : EShLangFragment;
    t.parsed_->shader = std::make_unique<glslang::TShader>(language);
    glslang::TShader& shader = *t.parsed_->shader;
    const std::string fileName(name);
    const char* strings[] = {t.text_.c_str()};
    const int lengths[] = {static_cast<int>(t.text_.size())};
    const char* names[] = {fileName.c_str()};
    shader.setStringsWithLengthsAndNames(strings, lengths, names, 1);
    // No client: GLSL as an OpenGL driver reads it (with one, glslang holds the program to
    // SPIR-V's rules, a location for every uniform).
    t.ok_ = shader.parse(GetDefaultResources(), 330, ECoreProfile, false, false, EShMsgDefault);
    t.log_ = shader.getInfoLog();
    if (t.parsed_->root() == nullptr) t.ok_ = false;
    return t;
}

std::string StageTree::lineText(int n) const {
    std::size_t at = 0;
    for (int i = 1; i < n; ++i) {
        at = text_.find('\n', at);
        if (at == std::string::npos) return {};
        ++at;
    }
    if (at > text_.size()) return {};
    const std::size_t end = text_.find('\n', at);
    std::string line = text_.substr(at, end == std::string::npos ? std::string::npos : end - at);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
}

ParsedStage parseStage(Stage stage, std::string_view name, const std::string& text) {
    const StageTree tree = StageTree::parse(stage, name, text);
    ParsedStage out;
    out.ok = tree.ok();
    out.log = tree.log();
    if (!out.ok) return out;
    const PoolScope pool;
    AssignmentWalk walk(out.assignments);
    tree.parsed().root()->traverse(&walk);
    return out;
}

}  // namespace phonglab::glsl
