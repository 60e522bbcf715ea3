// A domain, with every kind of name highlighted
// <- comment
DOMAIN Rover {
// <- keyword
//     ^ module
    TEMPORAL_MODULE temporal_module = [0, 1000], 1000;
//  ^ keyword
//                  ^ constant
//                                    ^ punctuation.bracket
//                                     ^ number
    PAR_TYPE NumericParameterType coordinate = [-100, +INF];
//           ^ type.builtin
//                                ^ type.definition
//                                              ^ operator
//                                                     ^ constant.builtin
    COMP_TYPE SingletonStateVariable Base (At(coordinate), <u> GoingTo(coordinate)) {
//            ^ type.builtin
//                                   ^ type.definition
//                                         ^ function
//                                            ^ type
//                                                          ^ attribute
//                                                             ^ function
        VALUE At(?x) [1, +INF] MEETS {
//      ^ keyword
//            ^ function.call
//               ^ variable.parameter
//                             ^ keyword
            GoingTo(?x2);
//          ^ function.call
            ?x = ?x2;
//          ^ variable.parameter
//             ^ operator
        }
    }
    COMPONENT RobotBase {FLEXIBLE robot_base(functional)} : Base;
//  ^ keyword
//            ^ variable
//                       ^ type.builtin
//                                ^ property
//                                           ^ attribute
//                                                          ^ type
    SYNCHRONIZE RobotBase.robot_base {
//              ^ variable
//                        ^ property
        VALUE GoingTo(?x) {
            cd1 Platine.platine.PointingAt(?pan = 0);
//              ^ variable
//                      ^ property
//                              ^ function.call
//                                         ^ variable.parameter
            DURING [0, +INF] [0, +INF] cd1;
//          ^ function.builtin
            cd1 MET-BY cd2;
//              ^ function.builtin
        }
    }
    /* block */
//  ^ comment
}
