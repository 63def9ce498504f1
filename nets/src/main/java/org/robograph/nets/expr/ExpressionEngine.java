package org.robograph.nets.expr;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;
import java.util.concurrent.ConcurrentHashMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.apache.commons.jexl3.JexlBuilder;
import org.apache.commons.jexl3.JexlEngine;
import org.apache.commons.jexl3.JexlException;
import org.apache.commons.jexl3.JexlFeatures;
import org.apache.commons.jexl3.JexlInfo;
import org.apache.commons.jexl3.JexlScript;
import org.robograph.nets.expr.internal.NetArithmetic;
import org.robograph.nets.expr.internal.SandboxPermissions;

/**
 * Compiles and checks net expressions. The JEXL engine is configured as a sandbox: no loops, no
 * assignments, no {@code new}, no lambdas or pragmas, no access to Java classes beyond a whitelist of
 * value methods, strict evaluation (undefined names, missing fields and arithmetic on null fail).
 * Thread-safe; compiled expressions are cached by source text.
 */
public final class ExpressionEngine {
    /** Top-level names in scope (NET-FORMAT.md). */
    public static final Set<String> SCOPE_NAMES = Set.of("params", "vars", "globals", "msg", "sender", "now", "timer");

    private static final ExpressionEngine SHARED = new ExpressionEngine();
    private static final int CACHE_LIMIT = 20_000;

    private final JexlEngine jexl;
    private final JexlFeatures features;
    private final Map<String, CompiledExpression> cache = new ConcurrentHashMap<>();

    private ExpressionEngine() {
        features = new JexlFeatures()
                .loops(false)
                .sideEffect(false)
                .sideEffectGlobal(false)
                .newInstance(false)
                .lambda(false)
                .thinArrow(false)
                .fatArrow(false)
                .pragma(false)
                .namespacePragma(false)
                .importPragma(false)
                .annotation(false)
                .localVar(false)
                .script(false)
                .register(false)
                .methodCall(true)
                .structuredLiteral(true);
        jexl = new JexlBuilder()
                .permissions(new SandboxPermissions())
                .arithmetic(new NetArithmetic())
                .features(features)
                .strict(true)
                .safe(false)
                .silent(false)
                .cache(0)
                .create();
    }

    public static ExpressionEngine shared() {
        return SHARED;
    }

    /** Compiles {@code source}, or throws {@link ExpressionSyntaxException} with the column. */
    public CompiledExpression compile(String source) {
        CompiledExpression cached = cache.get(source);
        if (cached != null) {
            return cached;
        }
        CompiledExpression compiled = new CompiledExpression(source, parse(source));
        // bounded: an editor checks every keystroke's text, and those must not pile up for the session
        if (cache.size() < CACHE_LIMIT) {
            cache.putIfAbsent(source, compiled);
        }
        return compiled;
    }

    private JexlScript parse(String source) {
        if (source.isBlank()) {
            throw new ExpressionSyntaxException(source, 1, "empty expression", null);
        }
        try {
            return jexl.createScript(features, new JexlInfo("expr", 1, 1), source);
        } catch (JexlException e) {
            JexlInfo info = e.getInfo();
            int column = info == null ? 1 : Math.max(1, info.getColumn());
            throw new ExpressionSyntaxException(source, column, syntaxMessage(e), e);
        }
    }

    private static String syntaxMessage(JexlException e) {
        if (e instanceof JexlException.Feature) {
            return "not allowed in net expressions: " + describe(e);
        }
        return "syntax error: " + describe(e);
    }

    /** JEXL's own detail without its location prefix. */
    static String describe(JexlException e) {
        String detail = e.getMessage();
        int at = detail.indexOf(' ');
        if (detail.startsWith("expr@") && at > 0) {
            detail = detail.substring(at + 1);
        }
        return detail.strip();
    }

    /**
     * Static problems of {@code source}: syntax (with its column), names not in scope, and
     * {@code vars.x} / {@code params.x} that the net does not declare. Empty when it is fine.
     */
    public List<ExpressionProblem> check(String source, DeclaredNames declared) {
        JexlScript script;
        try {
            script = compile(source).script();
        } catch (ExpressionSyntaxException e) {
            return List.of(new ExpressionProblem(e.column(), e.getMessage()));
        }
        List<ExpressionProblem> problems = new ArrayList<>();
        Set<String> unknown = new TreeSet<>();
        Set<List<String>> undeclared = new LinkedHashSet<>();
        for (List<String> path : script.getVariables()) {
            String root = path.get(0);
            if (!SCOPE_NAMES.contains(root)) {
                unknown.add(root);
            } else if (path.size() > 1 && (root.equals("params") || root.equals("vars"))
                    && !(root.equals("params") ? declared.params() : declared.vars()).contains(path.get(1))) {
                undeclared.add(path.subList(0, 2));
            }
        }
        for (String name : unknown) {
            problems.add(new ExpressionProblem(columnOf(source, Pattern.quote(name)),
                    "unknown name '" + name + "' (in scope: params, vars, globals, msg, sender, now, timer, last(...))"));
        }
        for (List<String> path : undeclared) {
            String kind = path.get(0).equals("params") ? "undeclared parameter '" : "undeclared variable '";
            problems.add(new ExpressionProblem(
                    columnOf(source, path.get(0) + "\\s*(?:\\.\\s*|\\[\\s*['\"])" + Pattern.quote(path.get(1))),
                    kind + path.get(1) + "'"));
        }
        problems.sort(Comparator.comparingInt(ExpressionProblem::column));
        return problems;
    }

    private static int columnOf(String source, String regex) {
        Matcher m = Pattern.compile("\\b" + regex + "\\b").matcher(source);
        return m.find() ? m.start() + 1 : 1;
    }
}
