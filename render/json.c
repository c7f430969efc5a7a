/* json.c - hand-written parser for the JSON subset scene.json uses.
 * Recursive descent into a small DOM; no external dependency. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "lg_render_internal.h"

typedef struct Parser {
    const char *p, *start;
    char *err; size_t errlen;
    int depth;
} Parser;

static int parse_value(Parser *ps, lgJson *out);

static void skip_ws(Parser *ps)
{
    while (*ps->p == ' ' || *ps->p == '\t' || *ps->p == '\n' || *ps->p == '\r')
        ps->p++;
}

static int fail(Parser *ps, const char *what)
{
    int line = 1;
    for (const char *c = ps->start; c < ps->p; c++)
        line += (*c == '\n');
    lgr_seterr(ps->err, ps->errlen, "json line %d: %s", line, what);
    return -1;
}

static int hexval(char c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* Strings: standard escapes; \u is encoded as UTF-8 (no surrogate pairing). */
static int parse_string(Parser *ps, char **out)
{
    ps->p++;   /* opening quote */
    size_t cap = 32, n = 0;
    char *s = malloc(cap);
    if (!s)
        return fail(ps, "out of memory");
    for (;;) {
        char c = *ps->p;
        if (c == '\0') { free(s); return fail(ps, "unterminated string"); }
        ps->p++;
        if (c == '"')
            break;
        char buf[4]; int nb = 1;
        buf[0] = c;
        if (c == '\\') {
            char e = *ps->p++;
            switch (e) {
            case '"': case '\\': case '/': buf[0] = e; break;
            case 'b': buf[0] = '\b'; break;
            case 'f': buf[0] = '\f'; break;
            case 'n': buf[0] = '\n'; break;
            case 'r': buf[0] = '\r'; break;
            case 't': buf[0] = '\t'; break;
            case 'u': {
                unsigned cp = 0;
                for (int i = 0; i < 4; i++) {
                    int h = hexval(*ps->p);
                    if (h < 0) { free(s); return fail(ps, "bad \\u escape"); }
                    cp = cp * 16 + (unsigned)h;
                    ps->p++;
                }
                if (cp < 0x80) { buf[0] = (char)cp; }
                else if (cp < 0x800) { buf[0] = (char)(0xC0 | (cp >> 6)); buf[1] = (char)(0x80 | (cp & 63)); nb = 2; }
                else { buf[0] = (char)(0xE0 | (cp >> 12)); buf[1] = (char)(0x80 | ((cp >> 6) & 63));
                       buf[2] = (char)(0x80 | (cp & 63)); nb = 3; }
                break;
            }
            default: free(s); return fail(ps, "bad escape");
            }
        }
        if (n + (size_t)nb + 1 > cap) {
            cap *= 2;
            char *ns = realloc(s, cap);
            if (!ns) { free(s); return fail(ps, "out of memory"); }
            s = ns;
        }
        memcpy(s + n, buf, (size_t)nb);
        n += (size_t)nb;
    }
    s[n] = '\0';
    *out = s;
    return 0;
}

static int push_item(Parser *ps, lgJson *parent, int *cap)
{
    if (parent->n == *cap) {
        *cap = *cap ? *cap * 2 : 4;
        lgJson *ni = realloc(parent->items, (size_t)*cap * sizeof *ni);
        if (!ni)
            return fail(ps, "out of memory");
        parent->items = ni;
    }
    memset(&parent->items[parent->n], 0, sizeof parent->items[0]);
    parent->n++;
    return 0;
}

static int parse_container(Parser *ps, lgJson *out, bool object)
{
    char close = object ? '}' : ']';
    int cap = 0;
    out->type = object ? lg_json_object : lg_json_array;
    ps->p++;
    skip_ws(ps);
    if (*ps->p == close) { ps->p++; return 0; }
    if (++ps->depth > 64)
        return fail(ps, "nesting too deep");
    for (;;) {
        skip_ws(ps);
        char *key = NULL;
        if (object) {
            if (*ps->p != '"')
                return fail(ps, "expected member name");
            if (parse_string(ps, &key))
                return -1;
            skip_ws(ps);
            if (*ps->p != ':') { free(key); return fail(ps, "expected ':'"); }
            ps->p++;
        }
        if (push_item(ps, out, &cap)) { free(key); return -1; }
        lgJson *item = &out->items[out->n - 1];
        item->key = key;
        if (parse_value(ps, item))
            return -1;
        skip_ws(ps);
        if (*ps->p == ',') { ps->p++; continue; }
        if (*ps->p == close) { ps->p++; break; }
        return fail(ps, object ? "expected ',' or '}'" : "expected ',' or ']'");
    }
    ps->depth--;
    return 0;
}

static int parse_value(Parser *ps, lgJson *out)
{
    skip_ws(ps);
    char c = *ps->p;
    if (c == '{' || c == '[')
        return parse_container(ps, out, c == '{');
    if (c == '"') {
        out->type = lg_json_string;
        return parse_string(ps, &out->string);
    }
    if (strncmp(ps->p, "true", 4) == 0) { out->type = lg_json_bool; out->number = 1; ps->p += 4; return 0; }
    if (strncmp(ps->p, "false", 5) == 0) { out->type = lg_json_bool; out->number = 0; ps->p += 5; return 0; }
    if (strncmp(ps->p, "null", 4) == 0) { out->type = lg_json_null; ps->p += 4; return 0; }
    if (c == '-' || (c >= '0' && c <= '9')) {
        char *end;
        out->type = lg_json_number;
        out->number = strtod(ps->p, &end);
        if (end == ps->p)
            return fail(ps, "bad number");
        ps->p = end;
        return 0;
    }
    return fail(ps, "unexpected character");
}

lgJson *lg_json_parse(const char *text, char *err, size_t errlen)
{
    Parser ps = { text, text, err, errlen, 0 };
    lgJson *root = calloc(1, sizeof *root);
    if (!root) { lgr_seterr(err, errlen, "out of memory"); return NULL; }
    if (parse_value(&ps, root) == 0) {
        skip_ws(&ps);
        if (*ps.p == '\0')
            return root;
        fail(&ps, "trailing characters");
    }
    lg_json_free(root);
    return NULL;
}

static void free_inner(lgJson *v)
{
    for (int i = 0; i < v->n; i++)
        free_inner(&v->items[i]);
    free(v->items);
    free(v->string);
    free(v->key);
}

void lg_json_free(lgJson *v)
{
    if (!v)
        return;
    free_inner(v);
    free(v);
}

const lgJson *lg_json_get(const lgJson *obj, const char *key)
{
    if (!obj || obj->type != lg_json_object)
        return NULL;
    for (int i = 0; i < obj->n; i++)
        if (strcmp(obj->items[i].key, key) == 0)
            return &obj->items[i];
    return NULL;
}

double lg_json_number_or(const lgJson *obj, const char *key, double def)
{
    const lgJson *v = lg_json_get(obj, key);
    return (v && v->type == lg_json_number) ? v->number : def;
}

const char *lg_json_string_or(const lgJson *obj, const char *key, const char *def)
{
    const lgJson *v = lg_json_get(obj, key);
    return (v && v->type == lg_json_string) ? v->string : def;
}
