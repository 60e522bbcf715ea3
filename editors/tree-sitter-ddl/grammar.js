/**
 * @file tree-sitter grammar for tgac's language: APSI DDL.3 domains, PDL problems,
 * tgac's PLAN and RELATION units (the grammar of record is grammar/ddl.lalrpop, its
 * tokens src/syntax/lexer.rs), and PLATINUm's plan text (src/plan/platinum_lexer.rs
 * and src/plan/platinum/parse.rs). A file is either a list of units or one PLATINUm
 * plan, as tgac tells them apart: a PLATINUm plan's first word is `horizon`.
 */

/* eslint-disable arrow-parens, camelcase */

const commaSep = (rule) => optional(seq(rule, repeat(seq(',', rule)), optional(',')));

/** A PLATINUm keyword: any case, as the reader compares them. */
const ci = (word) =>
  alias(
    token(prec(1, new RegExp(word.split('').map((c) => `[${c.toLowerCase()}${c.toUpperCase()}]`).join('')))),
    word,
  );

module.exports = grammar({
  name: 'ddl',

  extras: ($) => [/[\s\u00A0\uFEFF]/, $.line_comment, $.block_comment],

  word: ($) => $.identifier,

  rules: {
    source_file: ($) => choice(repeat($._unit), $.platinum_plan),

    _unit: ($) => choice($.domain, $.problem, $.plan, $.relation_definition, $.import),

    // ------------------------------------------------------------ lexical

    identifier: (_) => /[A-Za-z_]([A-Za-z0-9_@-]*[A-Za-z0-9_@])?/,
    variable: (_) => /\?[A-Za-z_]([A-Za-z0-9_@-]*[A-Za-z0-9_@])?/,
    integer: (_) => /[0-9]+/,
    infinity: (_) => 'INF',
    string: (_) => /"[^"\n]*"/,
    line_comment: (_) => token(choice(seq('//', /[^\n]*/), seq('#', /[^\n]*/))),
    block_comment: (_) => token(seq('/*', /[^*]*\*+([^/*][^*]*\*+)*/, '/')),

    // A name in relation statements: an identifier, or MEETS.
    _name: ($) => choice($.identifier, alias('MEETS', $.identifier)),

    number: ($) => seq(optional(choice('+', '-')), choice($.integer, $.infinity)),

    bound: ($) => seq('[', field('lower', $.number), ',', field('upper', $.number), ']'),

    flags: ($) => seq('<', commaSep($.flag), '>'),
    flag: ($) => choice($.identifier, '!', '?'),

    import: ($) => seq('IMPORT', field('target', choice($.string, $.identifier)), ';'),

    // ------------------------------------------------------------ domains

    domain: ($) => seq('DOMAIN', field('name', $.identifier), '{', repeat($._domain_element), '}'),

    _domain_element: ($) =>
      choice(
        $.temporal_module,
        $.parameter_type,
        $.component_type,
        $.component,
        $.synchronization,
        $.relation_definition,
        $.import,
      ),

    temporal_module: ($) =>
      seq(
        'TEMPORAL_MODULE',
        field('name', $.identifier),
        '=',
        field('range', $.bound),
        ',',
        field('resolution', $.number),
        ';',
      ),

    parameter_type: ($) =>
      seq(
        'PAR_TYPE',
        field('kind', $.identifier),
        field('name', $.identifier),
        '=',
        choice(field('range', $.bound), seq('{', commaSep(field('symbol', $.identifier)), '}')),
        ';',
      ),

    component_type: ($) =>
      seq(
        'COMP_TYPE',
        field('kind', $.identifier),
        field('name', $.identifier),
        '(',
        commaSep(choice($.value_declaration, $.number)),
        ')',
        optional($.transitions),
        optional(';'),
      ),

    value_declaration: ($) =>
      seq(
        optional($.flags),
        field('name', $.identifier),
        '(',
        commaSep(field('parameter_type', $.identifier)),
        ')',
      ),

    transitions: ($) => seq('{', repeat($.transition), '}'),

    transition: ($) =>
      seq('VALUE', field('value', $.decision), field('duration', $.bound), optional($.meets)),

    meets: ($) =>
      seq('MEETS', '{', repeat(choice(seq(field('successor', $.decision), ';'), seq($.constraint, ';'))), '}'),

    decision: ($) =>
      seq(optional($.flags), field('name', $.identifier), '(', commaSep($._parameter_value), ')'),

    _parameter_value: ($) => choice($.binding, $.variable, $.number, $.identifier),

    binding: ($) => seq(field('variable', $.variable), '=', field('value', choice($.number, $.identifier))),

    component: ($) =>
      seq(
        'COMPONENT',
        field('name', $.identifier),
        '{',
        repeat($.timeline_declaration),
        '}',
        ':',
        field('type', $.identifier),
        ';',
      ),

    timeline_declaration: ($) =>
      seq(
        field('kind', $.identifier),
        field('name', $.identifier),
        '(',
        commaSep(field('label', $.flag)),
        ')',
        optional(','),
      ),

    synchronization: ($) =>
      seq(
        'SYNCHRONIZE',
        field('component', $.identifier),
        '.',
        field('timeline', $.identifier),
        '{',
        repeat($.synchronization_rule),
        '}',
      ),

    synchronization_rule: ($) =>
      seq('VALUE', field('trigger', $.decision), '{', repeat($._statement), '}'),

    _statement: ($) => choice(seq($.token_declaration, ';'), seq($.constraint, ';'), $.relation),

    token_declaration: ($) =>
      seq(
        field('id', $._name),
        optional($.flags),
        field('component', $._name),
        '.',
        field('timeline', $._name),
        '.',
        field('value', $.decision),
        optional($.at),
      ),

    at: ($) => seq('AT', field('start', $.bound), field('end', $.bound), field('duration', $.bound)),

    // `[from] NAME bounds [to];`, the shapes of ddl.lalrpop's RelationUse.
    relation: ($) =>
      choice(
        seq(field('name', $._name), ';'),
        seq(field('name', $._name), repeat1(field('bound', $.bound)), optional(field('to', $._name)), ';'),
        seq(field('name', $._name), field('to', $._name), ';'),
        seq(field('from', $._name), field('name', $._name), repeat(field('bound', $.bound)), field('to', $._name), ';'),
        seq(field('from', $._name), field('name', $._name), repeat1(field('bound', $.bound)), ';'),
      ),

    // ------------------------------------------------------------ parameter constraints

    constraint: ($) =>
      seq(
        field('left', alias($._left_expression, $.expression)),
        field('operator', choice('=', '!=', '<', '<=', '>', '>=')),
        field('right', $.expression),
      ),

    // The left side never starts with a bare name (that would be a relation).
    _left_expression: ($) =>
      seq(
        choice($.variable, $.scaled_variable, $.integer, seq('-', $._factor)),
        repeat(seq(choice('+', '-'), $._factor)),
      ),

    expression: ($) =>
      seq(optional(choice('+', '-')), $._factor, repeat(seq(choice('+', '-'), $._factor))),

    _factor: ($) => choice($.variable, $.scaled_variable, $.integer, $.infinity, $.identifier),

    scaled_variable: ($) => seq(field('factor', $.integer), '*', field('variable', $.variable)),

    // ------------------------------------------------------------ problems and plans

    problem: ($) =>
      seq(
        'PROBLEM',
        field('name', $.identifier),
        '(',
        'DOMAIN',
        field('domain', $.identifier),
        ')',
        '{',
        repeat($._statement),
        '}',
      ),

    plan: ($) =>
      seq(
        'PLAN',
        field('name', $.identifier),
        '(',
        'DOMAIN',
        field('domain', $.identifier),
        ')',
        '{',
        repeat(choice($.horizon, $.plan_timeline, $.relation)),
        '}',
      ),

    horizon: ($) => seq('HORIZON', field('value', $.number), ';'),

    plan_timeline: ($) =>
      seq(
        choice('TIMELINE', 'OBSERVATION'),
        field('component', $.identifier),
        optional(seq('.', field('timeline', $.identifier))),
        '{',
        repeat($.plan_token),
        '}',
      ),

    plan_token: ($) =>
      seq(
        'TOKEN',
        field('id', $.identifier),
        field('value', choice($.decision, $.unallocated)),
        'END',
        field('end', $.bound),
        'DURATION',
        field('duration', $.bound),
        ';',
      ),

    unallocated: (_) => 'UNALLOCATED',

    // ------------------------------------------------------------ relation definitions

    relation_definition: ($) =>
      seq(
        'RELATION',
        field('name', $._name),
        '(',
        commaSep($.relation_parameter),
        ')',
        '{',
        repeat($.primitive),
        '}',
      ),

    relation_parameter: ($) => seq(field('variable', $.variable), optional(seq('=', field('default', $.bound)))),

    primitive: ($) =>
      seq(
        field('from', $.point),
        '->',
        field('to', $.point),
        optional(field('bound', choice($.variable, $.bound))),
        ';',
      ),

    point: ($) =>
      seq(field('base', $.identifier), optional(seq('.', field('end', choice($.identifier, alias('END', $.identifier)))))),

    // ------------------------------------------------------------ PLATINUm's plan text

    platinum_plan: ($) =>
      seq(ci('horizon'), '=', field('horizon', $.platinum_number), repeat($.platinum_section)),

    platinum_section: ($) =>
      seq(
        field('kind', choice(ci('plan'), ci('observation'))),
        '{',
        repeat(choice($.platinum_timelines, $.platinum_relations)),
        '}',
      ),

    platinum_timelines: ($) => seq(ci('timelines'), '{', repeat($.platinum_timeline), '}'),

    platinum_timeline: ($) =>
      seq(field('name', $.platinum_word), '{', repeat(choice($.platinum_token, $.platinum_gap)), '}'),

    platinum_token: ($) =>
      seq(
        ci('token'),
        field('id', $._platinum_id),
        repeat(field('tag', $.platinum_word)),
        '{',
        field('value', $.platinum_word),
        optional(seq('(', commaSep(field('parameter', choice($.platinum_word, $.platinum_number))), ')')),
        field('end', $.platinum_bound),
        field('duration', $.platinum_bound),
        '}',
      ),

    platinum_gap: ($) =>
      seq(
        ci('unallocated'),
        field('id', $._platinum_id),
        '{',
        field('end', $.platinum_bound),
        optional(field('duration', $.platinum_bound)),
        '}',
      ),

    platinum_bound: ($) =>
      seq(
        '[',
        field('lower', $.platinum_number),
        ',',
        field('upper', choice($.platinum_number, seq(optional('+'), $.platinum_infinity))),
        ']',
      ),

    platinum_infinity: (_) => token(prec(2, /[iI][nN][fF]([tT][yY])?/)),

    platinum_relations: ($) => seq(ci('relations'), '{', repeat($.platinum_relation), '}'),

    platinum_relation: ($) =>
      seq(
        field('from_timeline', $.platinum_word),
        field('from_id', $._platinum_id),
        field('name', $.platinum_word),
        repeat(field('bound', $.platinum_bound)),
        choice(
          field('time', $.platinum_number),
          seq(field('to_timeline', $.platinum_word), field('to_id', $._platinum_id)),
        ),
      ),

    _platinum_id: ($) => choice($.platinum_number, $.platinum_word),

    platinum_word: (_) => /[A-Za-z_][A-Za-z0-9_@.\-]*/,
    platinum_number: (_) => /-?[0-9]+(\.[0-9]+)?/,
  },
});
