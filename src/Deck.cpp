// SPDX-License-Identifier: BSD-3-Clause
#include "Deck.hpp"
#include <Teuchos_YamlParameterListCoreHelpers.hpp>
#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <sys/stat.h>

namespace Isph {

namespace {

std::string typeName(const Teuchos::ParameterEntry& e) {
  if (e.isList()) return "a map of keys";
  if (e.isType<int>()) return "an integer";
  if (e.isType<double>()) return "a number";
  if (e.isType<bool>()) return "true or false";
  if (e.isType<std::string>()) return "a string";
  return "a value of type " + e.getAny(false).typeName();
}

std::string valueText(const Teuchos::ParameterEntry& e) {
  std::ostringstream s;
  e.leftshift(s, false);
  return s.str();
}

bool isFree(const std::string& name, const std::vector<std::string>& free_sublists) {
  return std::find(free_sublists.begin(), free_sublists.end(), name) != free_sublists.end();
}

std::vector<std::string> keysOf(const Teuchos::ParameterList& l) {
  std::vector<std::string> k;
  for (auto it = l.begin(); it != l.end(); ++it) k.push_back(l.name(it));
  return k;
}

void resolveInto(const Teuchos::ParameterList& user, Teuchos::ParameterList& out, const std::string& prefix, const std::vector<std::string>& free_sublists) {
  for (auto it = user.begin(); it != user.end(); ++it) {
    const std::string& name = user.name(it);
    const std::string key = prefix + name;
    const Teuchos::ParameterEntry& got = user.entry(it);
    if (!out.isParameter(name)) {
      const std::string near = closestMatch(name, keysOf(out));
      throw DeckError("unknown key '" + key + "'" + (near.empty() ? "" : " (did you mean '" + prefix + near + "'?)") + "; run isph --help for the valid keys");
    }
    Teuchos::ParameterEntry& want = out.getEntry(name);
    if (want.isList()) {
      if (!got.isList()) throw DeckError("key '" + key + "' expects a map of keys, got '" + valueText(got) + "'");
      if (isFree(name, free_sublists))
        out.sublist(name).setParameters(Teuchos::getValue<Teuchos::ParameterList>(got));
      else
        resolveInto(Teuchos::getValue<Teuchos::ParameterList>(got), out.sublist(name), key + ".", free_sublists);
      continue;
    }
    if (got.isList()) throw DeckError("key '" + key + "' expects " + typeName(want) + ", got a map of keys");
    const std::string doc = want.docString();
    if (want.isType<double>() && got.isType<int>()) {  // YAML writes 2 for 2.0
      out.set(name, static_cast<double>(Teuchos::getValue<int>(got)), doc);
    } else if (want.isType<std::string>() && got.isType<bool>()) {  // YAML reads true/false as booleans: a word key that takes them too
      out.set(name, std::string(Teuchos::getValue<bool>(got) ? "true" : "false"), doc);
    } else if (want.getAny(false).type() == got.getAny(false).type()) {
      out.setEntry(name, got);
      out.getEntry(name).setDocString(doc);
    } else {
      throw DeckError("key '" + key + "' expects " + typeName(want) + ", got '" + valueText(got) + "'");
    }
  }
}

template <class T> T parseNumber(const std::string& key, const std::string& text, const char* expected) {
  errno = 0;
  char* end = nullptr;
  T v{};
  if constexpr (std::is_same<T, int>::value) {
    const long l = std::strtol(text.c_str(), &end, 10);
    if (l < INT32_MIN || l > INT32_MAX) errno = ERANGE;
    v = static_cast<int>(l);
  } else {
    v = std::strtod(text.c_str(), &end);
    if (!std::isfinite(v)) errno = ERANGE;
  }
  if (text.empty() || *end != '\0' || errno != 0) throw DeckError("--set " + key + " expects " + expected + ", got '" + text + "'");
  return v;
}

}  // namespace

std::string closestMatch(const std::string& word, const std::vector<std::string>& options) {
  std::string best;
  std::size_t best_d = std::max<std::size_t>(3, word.size() / 2) + 1;
  for (const auto& o : options) {
    std::vector<std::size_t> row(o.size() + 1);
    for (std::size_t j = 0; j <= o.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= word.size(); ++i) {
      std::size_t diag = row[0];
      row[0] = i;
      for (std::size_t j = 1; j <= o.size(); ++j) {
        const std::size_t up = row[j];
        row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (std::tolower(word[i - 1]) == std::tolower(o[j - 1]) ? 0 : 1)});
        diag = up;
      }
    }
    if (row[o.size()] < best_d) {
      best_d = row[o.size()];
      best = o;
    }
  }
  return best;
}

Teuchos::ParameterList readDeckFile(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) throw DeckError("cannot read deck '" + path + "': not a regular file");
  std::ifstream in(path);
  if (!in) throw DeckError("cannot read deck '" + path + "': " + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  return parseDeckText(text.str(), path);
}

namespace {
/// A deck is the one top-level map `isph`: any other top-level key is named (the YAML parser
/// would say "Parser failure", or drop a scalar one silently).
void checkTopLevel(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || std::isspace(static_cast<unsigned char>(line[0])) || line[0] == '#' || line[0] == '-' || line[0] == '.') continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;  // not a key: the parser will say what it is
    std::string key = line.substr(0, colon);
    while (!key.empty() && std::isspace(static_cast<unsigned char>(key.back()))) key.pop_back();
    if (key != "isph" && key.find_first_of("\"'{[") == std::string::npos)
      throw DeckError("deck '" + name + "' has the top-level key '" + key + "' (line " + std::to_string(number) +
                      "): a deck has the one top-level map `isph`, with every key inside it");
  }
}
}  // namespace

Teuchos::ParameterList parseDeckText(const std::string& text, const std::string& name) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw DeckError("deck '" + name + "' is empty");
  checkTopLevel(text, name);
  try {
    auto list = Teuchos::getParametersFromYamlString(text);
    return *list;
  } catch (const std::exception& e) {
    std::string what = e.what();
    if (what.size() > 400) what = what.substr(0, 400) + "...";
    for (char& c : what)  // the parser echoes the input: keep the message printable
      if ((c < 32 && c != '\n' && c != '\t') || static_cast<unsigned char>(c) > 126) c = '?';
    throw DeckError("deck '" + name + "' is not a valid YAML deck: " + what);
  }
}

Teuchos::ParameterList resolveDeck(const Teuchos::ParameterList& user, const Teuchos::ParameterList& valid, const std::vector<std::string>& free_sublists) {
  Teuchos::ParameterList out(valid);
  resolveInto(user, out, "", free_sublists);
  return out;
}

void applySetting(Teuchos::ParameterList& deck, const std::string& assignment, const std::vector<std::string>& free_sublists) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) throw DeckError("--set expects key=value, got '" + assignment + "'");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  Teuchos::ParameterList* list = &deck;
  std::string prefix;
  std::size_t start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (!list->isParameter(part)) {
      const std::string near = closestMatch(part, keysOf(*list));
      throw DeckError("--set: unknown key '" + prefix + part + "'" + (near.empty() ? "" : " (did you mean '" + prefix + near + "'?)"));
    }
    if (dot == std::string::npos) {
      Teuchos::ParameterEntry& e = list->getEntry(part);
      const std::string doc = e.docString();
      if (e.isList()) throw DeckError("--set: '" + key + "' is a map of keys; set one of its keys");
      if (e.isType<int>())
        list->set(part, parseNumber<int>(key, text, "an integer"), doc);
      else if (e.isType<double>())
        list->set(part, parseNumber<double>(key, text, "a number"), doc);
      else if (e.isType<bool>()) {
        if (text != "true" && text != "false") throw DeckError("--set " + key + " expects true or false, got '" + text + "'");
        list->set(part, text == "true", doc);
      } else if (e.isType<std::string>())
        list->set(part, text, doc);
      else
        throw DeckError("--set: '" + key + "' cannot be set from the command line");
      return;
    }
    if (!list->isSublist(part)) throw DeckError("--set: '" + prefix + part + "' is not a map of keys");
    list = &list->sublist(part);
    if (isFree(part, free_sublists)) {  // solver lists: any key, typed from the text
      const std::string rest = key.substr(dot + 1);
      char* end = nullptr;
      const long l = std::strtol(text.c_str(), &end, 10);
      if (!text.empty() && *end == '\0')
        list->set(rest, static_cast<int>(l));
      else {
        const double d = std::strtod(text.c_str(), &end);
        if (!text.empty() && *end == '\0')
          list->set(rest, d);
        else if (text == "true" || text == "false")
          list->set(rest, text == "true");
        else
          list->set(rest, text);
      }
      return;
    }
    prefix += part + ".";
    start = dot + 1;
  }
}

std::string deckToYaml(const Teuchos::ParameterList& deck) {
  std::ostringstream s;
  s << std::showpoint;  // else Teuchos warns on stdout that doubles could read back as integers
  Teuchos::writeParameterListToYamlOStream(deck, s);
  return s.str();
}

std::string describeDeck(const Teuchos::ParameterList& valid, const std::string& prefix) {
  std::ostringstream s;
  for (auto it = valid.begin(); it != valid.end(); ++it) {
    const auto& e = valid.entry(it);
    const std::string key = prefix + valid.name(it);
    if (e.isList()) {
      const auto& sub = Teuchos::getValue<Teuchos::ParameterList>(e);
      if (sub.numParams() == 0 && !e.docString().empty()) s << "  " << key << " (a map of keys, default empty): " << e.docString() << "\n";
      s << describeDeck(sub, key + ".");
      continue;
    }
    s << "  " << key << " (" << typeName(e) << ", default " << valueText(e) << ")";
    if (!e.docString().empty()) s << ": " << e.docString();
    s << "\n";
  }
  return s.str();
}

}  // namespace Isph
