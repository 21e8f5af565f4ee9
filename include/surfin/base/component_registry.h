#pragma once

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace surfin
{
  namespace base
  {
    /**
     * The components of one kind (the scenes of an application) chosen by
     * name in a .prm file, as ASPECT chooses its plugins: each component
     * registers its name, a description for the parameter documentation,
     * how it declares its parameters and how it is made. Components
     * register themselves when the program starts (a registration object
     * in their own file), so adding one is adding its file: no list
     * elsewhere names it.
     */
    template <typename Interface>
    class ComponentRegistry
    {
    public:
      struct Entry
      {
        std::string                                     description;
        std::function<void(dealii::ParameterHandler &)> declare_parameters;
        std::function<std::unique_ptr<Interface>()>     create;
      };

      /// Adds a component; @p is_default makes it the default choice.
      /// Throws std::logic_error if @p name is taken or a second default is
      /// given.
      void
      add(const std::string &name, Entry entry, const bool is_default = false)
      {
        // The order of registrations depends on the link order: a second
        // default would win by chance.
        if (is_default && !default_name.empty())
          throw std::logic_error("'" + name + "' and '" + default_name +
                                 "' are both registered as the default");
        if (!entries.emplace(name, std::move(entry)).second)
          throw std::logic_error("two components are registered as '" + name +
                                 "'");
        if (is_default)
          default_name = name;
      }

      /// The names in alphabetical order, for Patterns::Selection.
      std::string
      selection() const
      {
        std::string names;
        for (const auto &[name, entry] : entries)
          names += (names.empty() ? "" : "|") + name;
        return names;
      }

      /// The names in alphabetical order.
      std::vector<std::string>
      names() const
      {
        std::vector<std::string> list;
        for (const auto &[name, entry] : entries)
          list.push_back(name);
        return list;
      }

      /// The default, else the first name.
      std::string
      default_choice() const
      {
        if (!default_name.empty() || entries.empty())
          return default_name;
        return entries.begin()->first;
      }

      /// "name: description" of every component.
      std::string
      documentation() const
      {
        std::string text;
        for (const auto &[name, entry] : entries)
          text += (text.empty() ? "" : " ") + name + ": " + entry.description;
        return text;
      }

      /**
       * Declares the entry @p entry (in the current subsection) that chooses
       * a component, documented as @p what and the description of each.
       * Throws std::logic_error if nothing is registered: the program does
       * not link the library its components are in (@p library).
       */
      void
      declare_choice(dealii::ParameterHandler &prm,
                     const std::string        &entry,
                     const std::string        &what,
                     const std::string        &library) const
      {
        if (entries.empty())
          throw std::logic_error("nothing is registered for '" + entry +
                                 "': link " + library);
        prm.declare_entry(entry,
                          default_choice(),
                          dealii::Patterns::Selection(selection()),
                          what + " " + documentation());
      }

      /// Declares the parameters of every component (in the current
      /// subsection).
      void
      declare_parameters(dealii::ParameterHandler &prm) const
      {
        for (const auto &[name, entry] : entries)
          entry.declare_parameters(prm);
      }

      /// The component @p name (one of selection()).
      std::unique_ptr<Interface>
      create(const std::string &name) const
      {
        const auto entry = entries.find(name);
        if (entry == entries.end())
          throw std::logic_error("no component is registered as '" + name +
                                 "'");
        return entry->second.create();
      }

    private:
      std::map<std::string, Entry> entries;
      std::string                  default_name;
    };


    /**
     * Registers @p Component (with a static declare_parameters() and a
     * default constructor) under @p name in the registry that @p registry
     * returns, when the program starts: an object of this type at namespace
     * scope in the component's file. @p description documents it in the
     * parameter that chooses it; @p is_default makes it the choice of a
     * file that sets none.
     */
    template <typename Component, auto registry>
    struct Registration
    {
      Registration(const std::string &name,
                   const std::string &description,
                   const bool         is_default = false)
      {
        registry().add(name,
                       {description,
                        &Component::declare_parameters,
                        [] { return std::make_unique<Component>(); }},
                       is_default);
      }
    };
  } // namespace base
} // namespace surfin
