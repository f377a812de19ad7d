#pragma once
/// The scene language's PEGTL grammar: tokens, expressions, items and directives. Private to lang/.
///
/// A file is a list of items. An item is a directive, a `{ ... }` block, a reserved statement word (sphere,
/// translate, ...), a comma, or an expression. The grammar only fixes the shape of the text; the evaluator gives
/// the items their meaning (so directives may stand between any two items). Every token swallows the white space
/// and comments after it. Commit points use must<>, whose messages live in one table (grammar_errors.h).
#include <tao/pegtl.hpp>

namespace thrifty::lang::grammar {

namespace p = tao::pegtl;

// ---- Lexical -------------------------------------------------------------------------------------------------

struct line_comment : p::seq<p::two<'/'>, p::until<p::eolf>> {};
struct comment_rest : p::until<p::string<'*', '/'>> {};
struct block_comment : p::seq<p::string<'/', '*'>, p::must<comment_rest>> {};
struct skip : p::star<p::sor<p::plus<p::space>, line_comment, block_comment>> {};
template <class Rule>
struct token : p::seq<Rule, skip> {};

struct digits : p::plus<p::digit> {};
struct exponent : p::seq<p::one<'e', 'E'>, p::opt<p::one<'+', '-'>>, p::must<digits>> {};
struct number : p::seq<p::sor<p::seq<digits, p::opt<p::one<'.'>, p::star<p::digit>>>, p::seq<p::one<'.'>, digits>>,
                       p::opt<exponent>> {};

struct escape_code : p::one<'"', '\\', 'n', 't'> {};
struct escape : p::seq<p::one<'\\'>, p::must<escape_code>> {};
struct string_rest : p::until<p::one<'"'>, p::sor<escape, p::not_one<'\n', '\r'>>> {};
struct string_literal : p::seq<p::one<'"'>, p::must<string_rest>> {};

// Reserved words. Statement words stand alone as items; expression words start expressions.
struct kw_camera : TAO_PEGTL_KEYWORD("camera") {};
struct kw_location : TAO_PEGTL_KEYWORD("location") {};
struct kw_look_at : TAO_PEGTL_KEYWORD("look_at") {};
struct kw_up : TAO_PEGTL_KEYWORD("up") {};
struct kw_fov : TAO_PEGTL_KEYWORD("fov") {};
struct kw_angle : TAO_PEGTL_KEYWORD("angle") {};
struct kw_material : TAO_PEGTL_KEYWORD("material") {};
struct kw_diffuse : TAO_PEGTL_KEYWORD("diffuse") {};
struct kw_emission : TAO_PEGTL_KEYWORD("emission") {};
struct kw_triangle : TAO_PEGTL_KEYWORD("triangle") {};
struct kw_polygon : TAO_PEGTL_KEYWORD("polygon") {};
struct kw_box : TAO_PEGTL_KEYWORD("box") {};
struct kw_sphere : TAO_PEGTL_KEYWORD("sphere") {};
struct kw_subdivisions : TAO_PEGTL_KEYWORD("subdivisions") {};
struct kw_cylinder : TAO_PEGTL_KEYWORD("cylinder") {};
struct kw_segments : TAO_PEGTL_KEYWORD("segments") {};
struct kw_open : TAO_PEGTL_KEYWORD("open") {};
struct kw_cone : TAO_PEGTL_KEYWORD("cone") {};
struct kw_disc : TAO_PEGTL_KEYWORD("disc") {};
struct kw_mesh : TAO_PEGTL_KEYWORD("mesh") {};
struct kw_vertex_vectors : TAO_PEGTL_KEYWORD("vertex_vectors") {};
struct kw_face_indices : TAO_PEGTL_KEYWORD("face_indices") {};
struct kw_file : TAO_PEGTL_KEYWORD("file") {};
struct kw_union : TAO_PEGTL_KEYWORD("union") {};
struct kw_object : TAO_PEGTL_KEYWORD("object") {};
struct kw_translate : TAO_PEGTL_KEYWORD("translate") {};
struct kw_rotate : TAO_PEGTL_KEYWORD("rotate") {};
struct kw_scale : TAO_PEGTL_KEYWORD("scale") {};
struct kw_double_sided : TAO_PEGTL_KEYWORD("double_sided") {};
struct kw_name : TAO_PEGTL_KEYWORD("name") {};
struct kw_settings : TAO_PEGTL_KEYWORD("settings") {};
struct kw_variant : TAO_PEGTL_KEYWORD("variant") {};
struct kw_image : TAO_PEGTL_KEYWORD("image") {};
struct kw_radiosity : TAO_PEGTL_KEYWORD("radiosity") {};
struct kw_gather : TAO_PEGTL_KEYWORD("gather") {};

/// A reserved statement word, kept as an item (its text says which).
struct word : p::sor<kw_camera, kw_location, kw_look_at, kw_up, kw_fov, kw_angle, kw_material, kw_diffuse,
                     kw_emission, kw_triangle, kw_polygon, kw_box, kw_sphere, kw_subdivisions, kw_cylinder,
                     kw_segments, kw_open, kw_cone, kw_disc, kw_mesh, kw_vertex_vectors, kw_face_indices, kw_file,
                     kw_union, kw_object, kw_translate, kw_rotate, kw_scale, kw_double_sided, kw_name, kw_settings,
                     kw_variant, kw_image, kw_radiosity, kw_gather> {};

struct kw_rgb : TAO_PEGTL_KEYWORD("rgb") {};
/// A named constant: pi, the unit vectors x y z, and the boolean words.
struct constant : p::sor<TAO_PEGTL_KEYWORD("pi"), TAO_PEGTL_KEYWORD("x"), TAO_PEGTL_KEYWORD("y"),
                         TAO_PEGTL_KEYWORD("z"), TAO_PEGTL_KEYWORD("true"), TAO_PEGTL_KEYWORD("false"),
                         TAO_PEGTL_KEYWORD("on"), TAO_PEGTL_KEYWORD("off"), TAO_PEGTL_KEYWORD("yes"),
                         TAO_PEGTL_KEYWORD("no")> {};
/// A built-in function name (builtins.cpp gives each its meaning).
struct function_name
    : p::sor<TAO_PEGTL_KEYWORD("sin"), TAO_PEGTL_KEYWORD("cos"), TAO_PEGTL_KEYWORD("tan"), TAO_PEGTL_KEYWORD("asin"),
             TAO_PEGTL_KEYWORD("acos"), TAO_PEGTL_KEYWORD("atan2"), TAO_PEGTL_KEYWORD("atan"),
             TAO_PEGTL_KEYWORD("sqrt"), TAO_PEGTL_KEYWORD("pow"), TAO_PEGTL_KEYWORD("exp"), TAO_PEGTL_KEYWORD("log"),
             TAO_PEGTL_KEYWORD("abs"), TAO_PEGTL_KEYWORD("min"), TAO_PEGTL_KEYWORD("max"),
             TAO_PEGTL_KEYWORD("floor"), TAO_PEGTL_KEYWORD("ceil"), TAO_PEGTL_KEYWORD("mod"),
             TAO_PEGTL_KEYWORD("radians"), TAO_PEGTL_KEYWORD("degrees"), TAO_PEGTL_KEYWORD("vlength"),
             TAO_PEGTL_KEYWORD("vnormalize"), TAO_PEGTL_KEYWORD("vdot"), TAO_PEGTL_KEYWORD("vcross")> {};

struct reserved : p::sor<word, kw_rgb, constant, function_name> {};
struct identifier : p::seq<p::not_at<reserved>, p::identifier> {};

// ---- Expressions ---------------------------------------------------------------------------------------------

struct expression;
struct sum;

struct open_paren : token<p::one<'('>> {};
struct close_paren : token<p::one<')'>> {};
struct comma : token<p::one<','>> {};
/// A separator inside parentheses (not kept in the tree, unlike an item comma).
struct separator : token<p::one<','>> {};
struct vector_comma : token<p::one<','>> {};
struct vector_close : token<p::one<'>'>> {};

struct parenthesised : p::seq<open_paren, p::must<expression>, p::must<close_paren>> {};
/// `< a, b, c >`: components are sums, so a comparison inside must be parenthesised (as POV-Ray).
struct vector_component : p::seq<sum> {};
struct vector_literal
    : p::seq<token<p::one<'<'>>, p::must<vector_component>, p::must<vector_comma>, p::must<vector_component>,
             p::must<vector_comma>, p::must<vector_component>, p::must<vector_close>> {};
struct arguments : p::opt<expression, p::star<separator, p::must<expression>>> {};
struct function_call : p::seq<token<function_name>, p::must<open_paren>, arguments, p::must<close_paren>> {};
struct macro_call : p::seq<token<identifier>, open_paren, arguments, p::must<close_paren>> {};
struct variable : token<identifier> {};
struct unary;
struct colour : p::seq<token<kw_rgb>, p::must<unary>> {};
struct primary : p::sor<token<number>, token<string_literal>, vector_literal, parenthesised, colour, function_call,
                        token<constant>, macro_call, variable> {};
struct component_name : p::sor<TAO_PEGTL_KEYWORD("x"), TAO_PEGTL_KEYWORD("y"), TAO_PEGTL_KEYWORD("z")> {};
struct member : p::seq<token<p::one<'.'>>, p::must<token<component_name>>> {};
struct postfix : p::seq<primary, p::star<member>> {};
struct unary_operator : p::one<'-', '+', '!'> {};
struct negation : p::seq<token<unary_operator>, p::must<unary>> {};
struct unary : p::sor<negation, postfix> {};

struct product_operator : p::one<'*', '/'> {};
struct product : p::seq<unary, p::star<token<product_operator>, p::must<unary>>> {};
struct sum_operator : p::one<'+', '-'> {};
struct sum : p::seq<product, p::star<token<sum_operator>, p::must<product>>> {};
struct compare_operator : p::sor<p::string<'<', '='>, p::string<'>', '='>, p::string<'=', '='>, p::string<'!', '='>,
                                 p::one<'<'>, p::one<'>'>, p::one<'='>> {};
/// A vector written alone is never the left side of '<' or '>': `<0,0,0> <1,1,1>` is two items.
struct lone_vector : p::seq<vector_literal, p::not_at<p::one<'+', '-', '*', '/', '.', '=', '!'>>> {};
struct comparison : p::sor<lone_vector, p::seq<sum, p::opt<token<compare_operator>, p::must<sum>>>> {};
struct and_operator : p::one<'&'> {};
struct conjunction : p::seq<comparison, p::star<token<and_operator>, p::must<comparison>>> {};
struct or_operator : p::one<'|'> {};
struct disjunction : p::seq<conjunction, p::star<token<or_operator>, p::must<conjunction>>> {};
struct conditional_colon : token<p::one<':'>> {};
struct conditional : p::seq<disjunction, p::opt<token<p::one<'?'>>, p::must<expression>, p::must<conditional_colon>,
                                                p::must<expression>>> {};
struct expression : p::seq<conditional> {};

// ---- Items and directives ------------------------------------------------------------------------------------

struct item;
/// The items between an opener and its closer (a block's braces, a directive's #end).
struct body : p::star<item> {};
struct close_brace : token<p::one<'}'>> {};
struct block : p::seq<token<p::one<'{'>>, body, p::must<close_brace>> {};

template <char... Cs>
struct directive_word : p::seq<p::one<'#'>, p::keyword<Cs...>, skip> {};
struct hash_declare : directive_word<'d', 'e', 'c', 'l', 'a', 'r', 'e'> {};
struct hash_local : directive_word<'l', 'o', 'c', 'a', 'l'> {};
struct hash_include : directive_word<'i', 'n', 'c', 'l', 'u', 'd', 'e'> {};
struct hash_if : directive_word<'i', 'f'> {};
struct hash_elseif : directive_word<'e', 'l', 's', 'e', 'i', 'f'> {};
struct hash_else : directive_word<'e', 'l', 's', 'e'> {};
struct hash_end : directive_word<'e', 'n', 'd'> {};
struct hash_while : directive_word<'w', 'h', 'i', 'l', 'e'> {};
struct hash_for : directive_word<'f', 'o', 'r'> {};
struct hash_macro : directive_word<'m', 'a', 'c', 'r', 'o'> {};
struct hash_debug : directive_word<'d', 'e', 'b', 'u', 'g'> {};
struct hash_warning : directive_word<'w', 'a', 'r', 'n', 'i', 'n', 'g'> {};
struct hash_error : directive_word<'e', 'r', 'r', 'o', 'r'> {};

struct declared_name : token<identifier> {};
struct equals : token<p::one<'='>> {};
struct semicolon : token<p::one<';'>> {};
/// An object or material written out (`sphere { ... }`), or an expression ended by ';'.
struct declared_object : p::seq<token<word>, block, p::opt<token<p::one<';'>>>> {};
struct declared_value : p::sor<declared_object, p::seq<expression, p::must<semicolon>>> {};
struct declare_kind : p::sor<hash_declare, hash_local> {};
struct declare : p::seq<declare_kind, p::must<declared_name>, p::must<equals>, p::must<declared_value>> {};
struct include : p::seq<hash_include, p::must<expression>> {};
struct condition : p::seq<open_paren, p::must<expression>, p::must<close_paren>> {};
struct end_directive : hash_end {};
struct elseif_branch : p::seq<hash_elseif, p::must<condition>, body> {};
struct else_branch : p::seq<hash_else, body> {};
struct if_directive : p::seq<hash_if, p::must<condition>, body, p::star<elseif_branch>, p::opt<else_branch>,
                             p::must<end_directive>> {};
struct while_directive : p::seq<hash_while, p::must<condition>, body, p::must<end_directive>> {};
struct loop_variable : token<identifier> {};
struct for_open : open_paren {};
struct for_comma : separator {};
struct for_directive
    : p::seq<hash_for, p::must<for_open>, p::must<loop_variable>, p::must<for_comma>, p::must<expression>,
             p::must<for_comma>, p::must<expression>, p::opt<separator, p::must<expression>>,
             p::must<close_paren>, body, p::must<end_directive>> {};
struct macro_name : token<identifier> {};
struct parameter : token<identifier> {};
struct parameters : p::opt<parameter, p::star<separator, p::must<parameter>>> {};
struct macro_directive : p::seq<hash_macro, p::must<macro_name>, p::must<open_paren>, parameters,
                                p::must<close_paren>, body, p::must<end_directive>> {};
struct message_kind : p::sor<hash_debug, hash_warning, hash_error> {};
struct message_directive : p::seq<message_kind, p::must<expression>> {};
struct directive : p::sor<declare, include, if_directive, while_directive, for_directive, macro_directive,
                          message_directive> {};

struct item : p::sor<directive, block, token<word>, comma, expression> {};
struct end_of_file : p::eof {};
/// A whole scene or include file.
struct file : p::seq<skip, body, p::must<end_of_file>> {};
/// The value of a -D Name=value definition.
struct define_value : p::seq<skip, p::must<expression>, p::must<end_of_file>> {};

}  // namespace thrifty::lang::grammar
