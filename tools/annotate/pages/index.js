// The index: every object with its status, counts per status, filters, progress.
"use strict";

const statusSelect = document.getElementById("filter-status");
const categorySelect = document.getElementById("filter-category");
let shown = [];

function text(tag, value, cls) {
  const el = document.createElement(tag);
  el.textContent = value;
  if (cls) el.className = cls;
  return el;
}

async function load() {
  const params = new URLSearchParams();
  if (statusSelect.value) params.set("status", statusSelect.value);
  if (categorySelect.value) params.set("category", categorySelect.value);
  const response = await fetch("/api/objects?" + params.toString());
  const data = await response.json();
  if (!response.ok) {
    document.getElementById("summary").textContent = data.error;
    return;
  }
  const c = data.counts;
  const reviewed = c.accepted + c.edited + c.rejected;
  document.getElementById("summary").textContent =
    `${reviewed} of ${data.total} reviewed — ${c.proposed} proposed, ${c.accepted} accepted, ` +
    `${c.edited} edited, ${c.rejected} rejected, ${c.none} without an annotation` +
    (c.unreadable ? `, ${c.unreadable} unreadable` : "");
  document.getElementById("progress-bar").style.width =
    (data.total ? (100 * reviewed) / data.total : 0) + "%";
  if (categorySelect.options.length === 1)
    for (const cat of data.categories) categorySelect.add(new Option(cat, cat));
  const body = document.querySelector("#objects tbody");
  body.replaceChildren();
  shown = data.objects;
  for (const o of data.objects) {
    const row = document.createElement("tr");
    const link = document.createElement("a");
    link.href = "/object/" + encodeURIComponent(o.name);
    link.textContent = o.name;
    const cell = document.createElement("td");
    cell.append(link);
    const notes = [o.approximate ? "approximate" : "", o.texture_breaks ? "texture breaks it" : "",
                   o.problem || ""].filter(Boolean).join(", ");
    row.append(cell, text("td", o.category), text("td", o.status, "status-" + o.status),
               text("td", o.class || "—"), text("td", notes));
    body.append(row);
  }
}

function reviewFirstProposed() {
  const first = shown.find((o) => o.status === "proposed");
  if (first) location.href = "/object/" + encodeURIComponent(first.name);
}

statusSelect.addEventListener("change", load);
categorySelect.addEventListener("change", load);
document.getElementById("first-proposed").addEventListener("click", reviewFirstProposed);
document.addEventListener("keydown", (e) => {
  if (e.key === "Enter" && e.target.tagName !== "SELECT") reviewFirstProposed();
});
load();
