// The daemon's REST API (docs/api.md), as the viewer uses it. Every error answer is
// application/problem+json; it becomes an ApiError that keeps the problem for the caller.

export const apiBase = "/api/v1";

export class ApiError extends Error {
  constructor(status, problem) {
    super(problem?.detail || problem?.title || `HTTP ${status}`);
    this.status = status;
    this.problem = problem ?? {};
  }
}

async function request(method, path, body, headers = {}) {
  const init = { method, headers: { ...headers } };
  if (body !== undefined) {
    init.headers["Content-Type"] ??= "application/json";
    init.body = JSON.stringify(body);
  }
  const response = await fetch(apiBase + path, init);
  const text = await response.text();
  let json = null;
  try {
    json = text ? JSON.parse(text) : null;
  } catch {
    json = { detail: text };
  }
  if (!response.ok) throw new ApiError(response.status, json);
  return json;
}

export const listRuns = (limit = 100, pageToken = null) =>
  request("GET", `/runs?limit=${limit}` + (pageToken ? `&page_token=${encodeURIComponent(pageToken)}` : ""));

// Every run, following the pages.
export async function allRuns() {
  const runs = [];
  let token = null;
  do {
    const page = await listRuns(100, token);
    runs.push(...page.runs);
    token = page.next_page_token;
  } while (token);
  return runs;
}

export const getRun = (id) => request("GET", `/runs/${encodeURIComponent(id)}`);
export const controlRun = (id, action) =>
  request("POST", `/runs/${encodeURIComponent(id)}/${action}`);
// A merge patch of a run's steerable members, against the steering ETag the caller saw.
export const steerRun = (id, patch, etag) =>
  request("PATCH", `/runs/${encodeURIComponent(id)}`, patch,
          { "Content-Type": "application/merge-patch+json", ...(etag ? { "If-Match": etag } : {}) });
export const deleteRun = (id) => request("DELETE", `/runs/${encodeURIComponent(id)}`);
export const submitRun = (submission) => request("POST", "/runs", submission);
export const listPresets = () => request("GET", "/presets");
export const getPreset = (name) => request("GET", `/presets/${encodeURIComponent(name)}`);
export const getSchema = () => request("GET", "/schema");

// Records of the scalar series later than `since` (s), as {name: {unit, values}} with time_s.
export async function getSeries(id, since = null) {
  const query = since === null ? "" : `?since=${since}`;
  const answer = await request("GET", `/runs/${encodeURIComponent(id)}/series${query}`);
  const columns = {};
  for (const column of answer.columns) columns[column.name] = column;
  return columns;
}

export const streamUrl = (id) => {
  const scheme = location.protocol === "https:" ? "wss:" : "ws:";
  return `${scheme}//${location.host}${apiBase}/runs/${encodeURIComponent(id)}/stream`;
};
export const resultsUrl = (id) => `${apiBase}/runs/${encodeURIComponent(id)}/results.h5`;
export const getResultsSummary = (id) =>
  request("GET", `/runs/${encodeURIComponent(id)}/results.json`);

export const terminalStates = new Set(["succeeded", "failed", "cancelled"]);

// Studies: a base case x variations x seeds, each member x seed an ordinary run.
export const listStudies = () => request("GET", "/studies");
export const getStudy = (id) => request("GET", `/studies/${encodeURIComponent(id)}`);
export const getStudySummary = (id) => request("GET", `/studies/${encodeURIComponent(id)}/summary`);
export const cancelStudy = (id) => request("POST", `/studies/${encodeURIComponent(id)}/cancel`);
export const deleteStudy = (id) => request("DELETE", `/studies/${encodeURIComponent(id)}`);
export const studyResultsUrl = (id) => `${apiBase}/studies/${encodeURIComponent(id)}/results.h5`;
export const studySummaryCsvUrl = (id) => `${apiBase}/studies/${encodeURIComponent(id)}/summary?format=csv`;

// The whole series answer of a run ({"columns": [{name, unit, values}]}, time_s first), for the
// named columns only.
export const getSeriesColumns = (id, names) =>
  request("GET", `/runs/${encodeURIComponent(id)}/series?columns=${names.map(encodeURIComponent).join(",")}`);
