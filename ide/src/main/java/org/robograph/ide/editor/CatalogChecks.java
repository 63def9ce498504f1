package org.robograph.ide.editor;

import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.stream.Collectors;
import org.robograph.ide.editor.document.NetDocument;
import org.robograph.ide.editor.document.NetNode;
import org.robograph.ide.editor.document.TransitionNode;
import org.robograph.nets.expr.DeclaredNames;
import org.robograph.nets.model.Action;
import org.robograph.nets.model.NamedExpr;
import org.robograph.nets.model.Parameter;
import org.robograph.nets.model.Trigger;
import org.robograph.nets.model.Variable;

/**
 * The checks that need the message catalog, which the net validator does not know: {@code msg}
 * fields the trigger's type lacks, published fields the type does not declare, required fields left out.
 */
public final class CatalogChecks {
    private CatalogChecks() {
    }

    public static DeclaredNames declared(NetDocument doc) {
        return new DeclaredNames(
                doc.header().parameters().stream().map(Parameter::name).collect(Collectors.toSet()),
                doc.header().variables().stream().map(Variable::name).collect(Collectors.toSet()));
    }

    /** The message type whose payload {@code msg} is in the expressions of {@code node}. */
    public static Optional<MessageType> messageOf(NetNode node, MessageCatalog catalog) {
        if (node instanceof TransitionNode t && t.trigger().isPresent()
                && t.trigger().get() instanceof Trigger.OnMessage m) {
            return catalog.type(m.type());
        }
        return Optional.empty();
    }

    public static List<ProblemRow> check(NetDocument doc, MessageCatalog catalog) {
        List<ProblemRow> rows = new ArrayList<>();
        DeclaredNames none = DeclaredNames.none();
        for (NetNode n : allNodes(doc)) {
            Optional<MessageType> msg = messageOf(n, catalog);
            String where = (n instanceof TransitionNode ? "transition '" : "place '") + n.id() + "'";
            if (msg.isPresent() && n instanceof TransitionNode t && t.guard().isPresent()) {
                fieldProblems(t.guard().get().source(), msg, where + " guard", n, rows, none);
            }
            for (Action a : n.actions()) {
                for (NamedExpr e : expressions(a)) {
                    if (msg.isPresent()) {
                        fieldProblems(e.value().source(), msg, where + " " + e.name(), n, rows, none);
                    }
                }
                if (a instanceof Action.Publish p) {
                    publishProblems(p, catalog, where).forEach(m -> rows.add(new ProblemRow(Optional.of(n.key()), m)));
                }
            }
        }
        return rows;
    }

    /** Schema problems of one publish action: undeclared fields, missing required ones. */
    public static List<String> publishProblems(Action.Publish p, MessageCatalog catalog, String where) {
        List<String> out = new ArrayList<>();
        Optional<MessageType> type = catalog.type(p.type());
        if (type.isEmpty() || !type.get().hasSchema()) {
            return out;
        }
        Set<String> given = p.fields().stream().map(NamedExpr::name).collect(Collectors.toSet());
        for (String f : given) {
            if (!type.get().fields().containsKey(f)) {
                out.add(where + ": message '" + p.type() + "' has no field '" + f + "'");
            }
        }
        if (p.data().isEmpty()) {
            for (String r : type.get().required()) {
                if (!given.contains(r)) {
                    out.add(where + ": message '" + p.type() + "' needs field '" + r + "'");
                }
            }
        }
        return out;
    }

    private static void fieldProblems(String source, Optional<MessageType> msg, String where, NetNode n,
                                      List<ProblemRow> rows, DeclaredNames none) {
        for (String problem : ExpressionChecker.check(source, none, msg)) {
            if (problem.contains("has no field")) {
                rows.add(new ProblemRow(Optional.of(n.key()), where + ": " + problem));
            }
        }
    }

    /** The expressions of an action, named as the form names them. */
    public static List<NamedExpr> expressions(Action a) {
        List<NamedExpr> out = new ArrayList<>();
        if (a instanceof Action.Publish p) {
            p.to().ifPresent(e -> out.add(new NamedExpr("to", e)));
            out.addAll(p.fields());
            p.data().ifPresent(e -> out.add(new NamedExpr("data", e)));
        } else if (a instanceof Action.SetVariable s) {
            out.add(new NamedExpr(s.variable(), s.value()));
        } else if (a instanceof Action.StartTimer s) {
            out.add(new NamedExpr("seconds", s.seconds()));
        } else if (a instanceof Action.RunNet r) {
            r.id().ifPresent(e -> out.add(new NamedExpr("id", e)));
            r.to().ifPresent(e -> out.add(new NamedExpr("to", e)));
            r.priority().ifPresent(e -> out.add(new NamedExpr("priority", e)));
            out.addAll(r.args());
        } else if (a instanceof Action.CancelNet c) {
            out.add(new NamedExpr("id", c.id()));
        } else if (a instanceof Action.LogMessage l) {
            out.add(new NamedExpr("log", l.message()));
        }
        return out;
    }

    private static List<NetNode> allNodes(NetDocument doc) {
        List<NetNode> all = new ArrayList<>(doc.places());
        all.addAll(doc.transitions());
        return all;
    }
}
