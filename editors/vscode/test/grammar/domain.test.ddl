// SYNTAX TEST "source.ddl" "DDL.3 domains"
// A comment line
// <-- comment.line.double-slash.ddl punctuation.definition.comment.ddl
//   ^^^^^^^ comment.line.double-slash.ddl
/* a block
   comment */
// <-- comment.block.ddl
DOMAIN Rover {
// <------ keyword.declaration.domain.ddl
//     ^^^^^ entity.name.namespace.ddl
//           ^ punctuation.section.block.begin.ddl
    TEMPORAL_MODULE temporal_module = [0, 1000], 1000;
//  ^^^^^^^^^^^^^^^ keyword.declaration.ddl
//                  ^^^^^^^^^^^^^^^ variable.other.constant.ddl
//                                  ^ keyword.operator.comparison.ddl
//                                    ^ meta.interval.ddl punctuation.section.interval.begin.ddl
//                                     ^ meta.interval.ddl constant.numeric.integer.ddl
//                                      ^ meta.interval.ddl punctuation.separator.comma.ddl
//                                        ^^^^ meta.interval.ddl constant.numeric.integer.ddl
//                                            ^ punctuation.section.interval.end.ddl
//                                               ^^^^ constant.numeric.integer.ddl
//                                                   ^ punctuation.terminator.ddl
    PAR_TYPE NumericParameterType coordinate = [-100, +100];
//  ^^^^^^^^ keyword.declaration.type.ddl
//           ^^^^^^^^^^^^^^^^^^^^ support.type.kind.ddl
//                                ^^^^^^^^^^ entity.name.type.ddl
//                                              ^^^^ constant.numeric.integer.ddl
//                                                    ^^^^ constant.numeric.integer.ddl
    PAR_TYPE EnumerationParameterType mode = {low, high};
//           ^^^^^^^^^^^^^^^^^^^^^^^^ support.type.kind.ddl
//                                    ^^^^ entity.name.type.ddl

    COMP_TYPE SingletonStateVariable RobotBaseType (At(coordinate, coordinate), GoingTo(coordinate, coordinate)) {
//  ^^^^^^^^^ keyword.declaration.type.ddl
//            ^^^^^^^^^^^^^^^^^^^^^^ support.type.kind.ddl
//                                   ^^^^^^^^^^^^^ entity.name.type.ddl
//                                                  ^^ entity.name.function.value.ddl
//                                                                              ^^^^^^^ entity.name.function.value.ddl
        VALUE At(?x, ?y) [1, +INF] MEETS {
//      ^^^^^ keyword.other.ddl
//            ^^ entity.name.function.value.ddl
//               ^^ variable.parameter.ddl
//               ^ punctuation.definition.variable.ddl
//                       ^ punctuation.section.interval.begin.ddl
//                        ^ constant.numeric.integer.ddl
//                           ^ meta.interval.ddl keyword.operator.sign.ddl
//                            ^^^ meta.interval.ddl constant.language.infinity.ddl
//                                 ^^^^^ keyword.other.meets.ddl
            GoingTo(?x2, ?y2);
//          ^^^^^^^ entity.name.function.value.ddl
//                  ^^^ variable.parameter.ddl
        }
        // a traverse takes 10 to 30 s
//      ^^^^^^^^^^^^^^^^^^^^^^^^^^^^^^ comment.line.double-slash.ddl
//                       ^^ - constant.numeric.integer.ddl
        VALUE <u> GoingTo(?x, ?y) [10, 30] MEETS {
//            ^ punctuation.definition.flag.begin.ddl
//             ^ storage.modifier.flag.ddl
//              ^ punctuation.definition.flag.end.ddl
//                ^^^^^^^ entity.name.function.value.ddl
            At(?x2, ?y2);
            ?x = ?x2;
//          ^^ variable.parameter.ddl
//             ^ keyword.operator.comparison.ddl
            ?d <= 2 * ?x - 1;
//             ^^ keyword.operator.comparison.ddl
//                ^ constant.numeric.integer.ddl
//                  ^ keyword.operator.arithmetic.ddl
//                         ^ constant.numeric.integer.ddl
        }
        VALUE <!> Broken() [0, INF];
//             ^ storage.modifier.flag.ddl
//                             ^^^ constant.language.infinity.ddl
    }
    COMP_TYPE RenewableResource EnergyType(10)
//            ^^^^^^^^^^^^^^^^^ support.type.kind.ddl
//                              ^^^^^^^^^^ entity.name.type.ddl
//                                         ^^ constant.numeric.integer.ddl

    COMPONENT RobotBase {FLEXIBLE robot_base(functional)} : RobotBaseType;
//  ^^^^^^^^^ keyword.declaration.component.ddl
//            ^^^^^^^^^ variable.other.component.ddl
//                       ^^^^^^^^ support.type.kind.ddl
//                                ^^^^^^^^^^ variable.other.property.timeline.ddl
//                                           ^^^^^^^^^^ storage.modifier.label.ddl
//                                                        ^ punctuation.separator.type.ddl
//                                                          ^^^^^^^^^^^^^ entity.name.type.ddl
//                                                                       ^ punctuation.terminator.ddl
    COMPONENT Window {
        FLEXIBLE window(uncontrollable)
//      ^^^^^^^^ support.type.kind.ddl
//               ^^^^^^ variable.other.property.timeline.ddl
//                      ^^^^^^^^^^^^^^ storage.modifier.label.ddl
    } : VisibilityType;
//      ^^^^^^^^^^^^^^ entity.name.type.ddl

    SYNCHRONIZE RobotBase.robot_base {
//  ^^^^^^^^^^^ keyword.declaration.ddl
//              ^^^^^^^^^ variable.other.component.ddl
//                       ^ punctuation.accessor.ddl
//                        ^^^^^^^^^^ variable.other.property.timeline.ddl
        VALUE GoingTo(?x, ?y) {
//            ^^^^^^^ entity.name.function.value.ddl
            cd1 <c> Platine.platine.PointingAt(?pan = 0, ?tilt = -5);
//          ^^^ variable.other.token.ddl
//              ^ punctuation.definition.flag.begin.ddl
//               ^ storage.modifier.flag.ddl
//                  ^^^^^^^ variable.other.component.ddl
//                          ^^^^^^^ variable.other.property.timeline.ddl
//                                  ^^^^^^^^^^ entity.name.function.value.ddl
//                                                               ^^ constant.numeric.integer.ddl
            DURING [0, +INF] [0, +INF] cd1;
//          ^^^^^^ support.function.relation.ddl
            cd1 STARTS-DURING [0, 5] [0, 5] cd2;
//              ^^^^^^^^^^^^^ support.function.relation.ddl
            cd1 met-by cd2;
//              ^^^^^^ support.function.relation.ddl
            END-END [0, 1] cd1;
//          ^^^^^^^ support.function.relation.ddl
            cd2 MEETS cd3;
//              ^^^^^ support.function.relation.ddl
        }
    }

    RELATION NEAR (?gap = [0, 10]) {
//  ^^^^^^^^ keyword.declaration.relation.ddl
//           ^^^^ entity.name.function.relation.ddl
//                 ^^^^ variable.parameter.ddl
        ref.END -> tgt.start ?gap;
//          ^^^ keyword.other.ddl
//              ^^ keyword.operator.arrow.ddl
//                           ^^^^ variable.parameter.ddl
    }
    IMPORT "common.ddl";
//  ^^^^^^ keyword.control.import.ddl
//         ^^^^^^^^^^^^ string.quoted.double.ddl
}
// <- punctuation.section.block.end.ddl
