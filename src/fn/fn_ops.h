#pragma once
// The opcode table of function graphs, the one list of opcodes: operand slots (in their canonical
// order) and the result type each opcode implies. Shared by the text form, the type checker, the
// compiler and the grammars.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/value.h"

namespace mm {

struct FnOpInfo {
  std::string_view name;
  std::vector<std::string_view> slots;  // canonical order; empty for leaves
  bool leaf = false;                    // const_*, get_*, Pi: no operands, data only
  std::optional<ValueType> result;      // the result type, when the opcode fixes it
  std::string_view result_as;           // else the operand whose type it takes (empty: none)
};

// nullptr for opcodes outside the table (e.g. `instance`, or unknown names).
const FnOpInfo* find_fn_op(std::string_view op);
// Every opcode of the table, in table order.
const std::vector<FnOpInfo>& fn_ops();

// The result type an opcode implies from its operand types (slot -> type), or nullopt when the
// opcode does not determine it (instance, unknown opcodes, a missing operand it depends on).
// This is not type checking: operands are not validated here.
std::optional<ValueType> implied_result_type(std::string_view op,
                                             const std::map<std::string, ValueType>& operands);

// The const_* opcode that holds a literal of type `t` (const_float1, const_int2, ...); empty for
// types without one (strings, gradients, curves).
std::string_view const_opcode(ValueType t);

}  // namespace mm
