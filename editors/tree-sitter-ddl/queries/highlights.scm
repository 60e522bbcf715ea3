; Highlights for tgac's language (DDL.3, PDL, PLAN, RELATION) and PLATINUm's plan text.
; Capture names are those Neovim, Helix and Zed share.

(line_comment) @comment
(block_comment) @comment
(string) @string

[
  "DOMAIN" "TEMPORAL_MODULE" "PAR_TYPE" "COMP_TYPE" "COMPONENT" "SYNCHRONIZE"
  "PROBLEM" "PLAN" "RELATION"
] @keyword

[
  "VALUE" "MEETS" "AT" "HORIZON" "TIMELINE" "OBSERVATION" "TOKEN" "END" "DURATION"
] @keyword

"IMPORT" @keyword.import

[
  "horizon" "plan" "observation" "timelines" "relations" "token" "unallocated"
] @keyword

(integer) @number
(platinum_number) @number
(infinity) @constant.builtin
(platinum_infinity) @constant.builtin
(unallocated) @constant.builtin
(number ["+" "-"] @operator)

(variable) @variable.parameter

(flag) @attribute
(flags ["<" ">"] @punctuation.bracket)

; declarations
(domain name: (identifier) @module)
(problem name: (identifier) @module domain: (identifier) @module)
(plan name: (identifier) @module domain: (identifier) @module)
(temporal_module name: (identifier) @constant)
(parameter_type kind: (identifier) @type.builtin name: (identifier) @type.definition)
(parameter_type symbol: (identifier) @constant)
(component_type kind: (identifier) @type.builtin name: (identifier) @type.definition)
(value_declaration name: (identifier) @function)
(value_declaration parameter_type: (identifier) @type)
(component name: (identifier) @variable type: (identifier) @type)
(timeline_declaration kind: (identifier) @type.builtin name: (identifier) @property)
(timeline_declaration label: (flag) @attribute)
(synchronization component: (identifier) @variable timeline: (identifier) @property)

; values, tokens, relations
(decision name: (identifier) @function.call)
(token_declaration id: (identifier) @label)
(token_declaration component: (identifier) @variable timeline: (identifier) @property)
(plan_timeline component: (identifier) @variable)
(plan_timeline timeline: (identifier) @property)
(plan_token id: (identifier) @label)
(relation name: (identifier) @function.builtin)
(relation from: (identifier) @label)
(relation to: (identifier) @label)
(relation_definition name: (identifier) @function)
(binding value: (identifier) @constant)

; PLATINUm's plan text
(platinum_timeline name: (platinum_word) @variable)
(platinum_token value: (platinum_word) @function.call)
(platinum_token parameter: (platinum_word) @constant)
(platinum_token tag: (platinum_word) @attribute)
(platinum_relation name: (platinum_word) @function.builtin)
(platinum_relation from_timeline: (platinum_word) @variable)
(platinum_relation to_timeline: (platinum_word) @variable)

["=" "!=" "<=" ">=" "->" "*"] @operator
(constraint operator: ["<" ">"] @operator)
(expression ["+" "-"] @operator)

["{" "}" "(" ")" "[" "]"] @punctuation.bracket
["," ";" "." ":"] @punctuation.delimiter
